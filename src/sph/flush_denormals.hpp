#pragma once

#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace tribosph::sph {

/// While it lives, when `on`, this thread's SSE/AVX arithmetic reads and makes denormal numbers
/// as zero (x86-64 MXCSR flush-to-zero and denormals-are-zero); its mode before is restored at
/// its end. The mixed-precision pair loop takes it: float's denormals (below 1.2e-38, where a
/// product of small velocity or acceleration offsets lands) cost a micro-coded assist each.
class FlushDenormals {
  public:
    explicit FlushDenormals(bool on) {
#if defined(__x86_64__)
        if (on) {
            saved_ = _mm_getcsr();
            _mm_setcsr(saved_ | flush_bits);
            set_ = true;
        }
#else
        (void)on;
#endif
    }
    ~FlushDenormals() {
#if defined(__x86_64__)
        if (set_) _mm_setcsr(saved_);
#endif
    }
    FlushDenormals(const FlushDenormals&) = delete;
    FlushDenormals& operator=(const FlushDenormals&) = delete;

  private:
    static constexpr unsigned flush_bits = 0x8040;  // FTZ (bit 15) | DAZ (bit 6)
    unsigned saved_ = 0;
    bool set_ = false;
};

}  // namespace tribosph::sph
