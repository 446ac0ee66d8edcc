/* Skog version: one place that says which release a build is.
 *
 * SKOG_VERSION_MAJOR is the ABI major: it names the SONAME
 * (libskog.so.MAJOR) and changes only when the ABI breaks. */
#ifndef SKOG_VERSION_H
#define SKOG_VERSION_H

#define SKOG_VERSION_MAJOR 0
#define SKOG_VERSION_MINOR 2
#define SKOG_VERSION_PATCH 0

#define SKOG_VERSION_NUMBER \
  (SKOG_VERSION_MAJOR * 10000 + SKOG_VERSION_MINOR * 100 + SKOG_VERSION_PATCH)

#define SKOG_STRINGIFY_(x) #x
#define SKOG_STRINGIFY(x) SKOG_STRINGIFY_(x)
#define SKOG_VERSION_STRING                                                  \
  SKOG_STRINGIFY(SKOG_VERSION_MAJOR) "." SKOG_STRINGIFY(SKOG_VERSION_MINOR) \
  "." SKOG_STRINGIFY(SKOG_VERSION_PATCH)

/* Exported symbols are marked; everything else is hidden (-fvisibility). */
#if defined(_WIN32)
#define SKOG_API __declspec(dllexport)
#elif defined(__GNUC__) && __GNUC__ >= 4
#define SKOG_API __attribute__((visibility("default")))
#else
#define SKOG_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* SKOG_VERSION_NUMBER of the library actually loaded (may differ from the
 * header a program was compiled against). */
SKOG_API unsigned skog_version_number(void);
SKOG_API const char *skog_version_string(void);

#ifdef __cplusplus
}
#endif
#endif /* SKOG_VERSION_H */
