// Which optional x86 instruction sets this CPU has, for the few loops that carry an AVX2 path next to
// their baseline one (tangent frames, the height -> normal table, compare's FLIP).
#pragma once

#if defined(__x86_64__) && defined(__GNUC__)
#define WRINKLE_X86_DISPATCH 1 // GCC/Clang on x86-64: [[gnu::target("avx2")]] functions and the check below
#endif

namespace wrinkle {

// Asked of the CPU (and the OS's saved register state) once per process.
inline bool cpuHasAvx2() {
#if WRINKLE_X86_DISPATCH
    static const bool avx2 = __builtin_cpu_supports("avx2");
    return avx2;
#else
    return false;
#endif
}

} // namespace wrinkle
