// What the compiler was told of the target (by the tests' flags, not the processor it runs on):
// whether it has fused multiply-add, which -ffp-contract=fast would use for a*b+c.
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
extern const bool same_bits_fma = true;
#define SAME_BITS_FMA "with fused multiply-add"
#else
extern const bool same_bits_fma = false;
#define SAME_BITS_FMA "without fused multiply-add: these flags cannot show a contraction"
#endif
#if defined(__x86_64__)
#define SAME_BITS_ARCH "x86-64"
#elif defined(__aarch64__)
#define SAME_BITS_ARCH "AArch64"
#else
#define SAME_BITS_ARCH "this processor"
#endif
#if defined(__clang__)
#define SAME_BITS_COMPILER "Clang " __clang_version__
#elif defined(__GNUC__)
#define SAME_BITS_COMPILER "GCC " __VERSION__
#else
#define SAME_BITS_COMPILER "this compiler"
#endif
extern const char* const same_bits_target = SAME_BITS_ARCH " " SAME_BITS_FMA ", by " SAME_BITS_COMPILER;
