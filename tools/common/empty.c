/* Keeps the tool support library non-empty before any shared code exists. */
typedef int sonine_tool_common_empty;
