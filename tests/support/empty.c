/* Keeps the support library non-empty before any helper exists. */
typedef int sonine_test_support_empty;
