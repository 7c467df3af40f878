#ifndef lumenAlwaysInline_h
#define lumenAlwaysInline_h

// For the functions in the innermost loop of every ray (sampling, the per-sample kernels): make
// sure they are inlined, so that each is the code of the module that calls it, compiled for its
// instruction set, and never an out-of-line copy from another module.
#if defined(__GNUC__)
#define LUMEN_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define LUMEN_ALWAYS_INLINE inline
#endif

#endif
