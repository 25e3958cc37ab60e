//! The stepping kernels compiled for the processor's vector extension, chosen at run time.
//!
//! On x86-64 the build targets the baseline (SSE2), which every such processor runs. Most of
//! them also have AVX2: 4-wide registers and three-operand instructions, which halve the
//! stage sums' instructions and drop the register copies around scalar arithmetic. Without
//! fused multiply-add (not enabled here, and never formed from a separate multiply and add)
//! every operation rounds as it does in SSE2, so a kernel run through [`vectorised`] gives the
//! same results to the bit; only its speed differs.

use std::sync::atomic::{AtomicBool, Ordering};

/// A kernel that [`vectorised`] can compile both ways: `run` must be `#[inline(always)]`, so
/// that its body, and what it inlines, is compiled into each copy (a closure or a function
/// passed by value would stay a function of its own, compiled for the baseline only).
pub trait Kernel {
    /// The kernel's arguments, as one value.
    type Args;
    /// What it returns.
    type Output;
    /// The kernel.
    fn run(args: Self::Args) -> Self::Output;
}

/// Whether [`vectorised`] may take the AVX2 copies (on unless [`set_vectorised`] turned it off).
static ALLOWED: AtomicBool = AtomicBool::new(true);

/// Allows or forbids the AVX2 copies from here on, for the whole process: for tests and
/// benchmarks that compare the two (the results are the same; the speed is not).
pub fn set_vectorised(allowed: bool) {
    ALLOWED.store(allowed, Ordering::Relaxed);
}

/// Whether [`vectorised`] takes the AVX2 copies: the processor has AVX2 and they are allowed.
#[inline(always)]
pub fn uses_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && ALLOWED.load(Ordering::Relaxed)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// `K::run(args)`, compiled with AVX2 if this processor has it (detected once by the
/// standard library, then a cached flag) and [`set_vectorised`] did not forbid it, else as
/// built.
#[inline(always)]
pub fn vectorised<K: Kernel>(args: K::Args) -> K::Output {
    #[cfg(target_arch = "x86_64")]
    {
        if uses_avx2() {
            #[allow(unsafe_code)]
            // SAFETY: `with_avx2` needs AVX2, which the processor was just found to have.
            return unsafe { with_avx2::<K>(args) };
        }
    }
    baseline::<K>(args)
}

/// `K::run(args)` as built, out of line: a caller that inlines [`vectorised`] (a right-hand
/// side called from a stage kernel) then holds a test and two calls, not a second copy of the
/// kernel.
#[inline(never)]
fn baseline<K: Kernel>(args: K::Args) -> K::Output {
    K::run(args)
}

/// `K::run(args)`, with AVX2 enabled for everything inlined into it.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn with_avx2<K: Kernel>(args: K::Args) -> K::Output {
    K::run(args)
}
