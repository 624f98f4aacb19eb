/* libfcg: the one export macro. Everything not marked FCG_API is hidden. */
#ifndef FCG_EXPORT_H
#define FCG_EXPORT_H

#if defined(FCG_STATIC)
#  define FCG_API
#elif defined(__GNUC__) || defined(__clang__)
#  define FCG_API __attribute__((visibility("default")))
#else
#  define FCG_API
#endif

#ifdef __cplusplus
#  define FCG_BEGIN_DECLS extern "C" {
#  define FCG_END_DECLS }
#else
#  define FCG_BEGIN_DECLS
#  define FCG_END_DECLS
#endif

#endif /* FCG_EXPORT_H */
