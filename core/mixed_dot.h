// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <cstddef>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace motiondex {

// u·v of a query's vector (double) and a stored one (single precision),
// summed in double precision: the inner loop of Ψ over a library. Eigen
// evaluates the dot of a cast one scalar at a time; converting four floats per
// step with SSE2 (every x86-64 has it) costs a quarter more than a dot of two
// double vectors when both are in cache, and reads half the bytes when not.
inline double mixedDot(const double *u, const float *v, std::ptrdiff_t n)
{
    double sum = 0.0;
    std::ptrdiff_t j = 0;
#if defined(__SSE2__)
    __m128d low = _mm_setzero_pd(), high = _mm_setzero_pd();
    for (; j + 4 <= n; j += 4) {
        const __m128 four = _mm_loadu_ps(v + j);
        low = _mm_add_pd(low, _mm_mul_pd(_mm_loadu_pd(u + j), _mm_cvtps_pd(four)));
        high = _mm_add_pd(high, _mm_mul_pd(_mm_loadu_pd(u + j + 2), _mm_cvtps_pd(_mm_movehl_ps(four, four))));
    }
    const __m128d both = _mm_add_pd(low, high);
    sum = _mm_cvtsd_f64(both) + _mm_cvtsd_f64(_mm_unpackhi_pd(both, both));
#endif
    for (; j < n; ++j)
        sum += u[j] * double(v[j]);
    return sum;
}

} // namespace motiondex
