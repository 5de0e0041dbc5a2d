/* sonine_api.h: the export macro of the public API.
 *
 * Every function declared in a public header is marked SONINE_API.  The library is built
 * with hidden default visibility, so only the marked functions are exported from the shared
 * library; everything else stays internal to it.  For a static build or a consumer the macro
 * only states the intent. */
#ifndef SONINE_API_H
#define SONINE_API_H

#if defined(_WIN32) || defined(__CYGWIN__)
#  if defined(SONINE_BUILDING_DLL)
#    define SONINE_API __declspec(dllexport)
#  else
#    define SONINE_API
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define SONINE_API __attribute__((visibility("default")))
#else
#  define SONINE_API
#endif

#endif
