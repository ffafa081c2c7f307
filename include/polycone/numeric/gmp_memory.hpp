#pragma once
// GMP's memory functions with a per-thread cache of small blocks (opt-in, process-wide).
//
// Every nonzero GMP number owns a heap block of its limbs, and an exact answer holds one
// number per entry: the 8-cube's 256 vertices in R^9 are 2,304 blocks of one limb. Made and
// freed by the thousand, they are most of an output-heavy conversion's time in malloc's slow
// paths (cube_d08.ine: 40% in _int_malloc, unlink_chunk, malloc_consolidate and _int_free).
// The cache keeps freed blocks of up to kGmpCachedBytes (8 limbs) on a list per size class
// and per thread, and hands them out again before asking malloc: a cached block costs a few
// instructions, and no lock (a block freed on another thread than its own joins that
// thread's lists). Larger blocks, and every block a full list does not take, go to GMP's
// previous functions (the default ones: malloc, and abort with GMP's message when memory
// runs out, as before).
//
// The command-line tool installs it at start. A program that links the library may call
// use_gmp_block_cache() first thing in main(): GMP allows its memory functions to change
// only while no GMP number exists, so the call belongs before any number (and any thread
// that makes them) is created. The Python module does not install it (the interpreter may
// hold other modules' GMP numbers by the time it is imported). Answers never depend on it.
#include <cstddef>

namespace polycone {

/// Blocks up to this many bytes are cached (GMP asks for whole limbs: 1 to 8 of them).
inline constexpr std::size_t kGmpCachedBytes = 64;
/// At most this many bytes of blocks of each size class stay on one thread's list; a block
/// freed past it goes back to malloc (so a thread holds at most 32 MB of cached blocks, and
/// only blocks it once held in live numbers). 4 MB holds the 12-cube's answer (53,248
/// one-limb entries) several times over; a bound of 16,384 blocks a class did not, and its
/// overflow cost cube_d12.ine 20% in malloc's slow paths (bench/RESULTS.md section 29).
inline constexpr std::size_t kGmpCachedBytesPerClass = std::size_t(4) << 20;

/// The bound of kGmpCachedBytesPerClass in blocks of `limbs` limbs (1 to 8).
constexpr std::size_t gmp_cached_blocks_per_class(std::size_t limbs) {
  return kGmpCachedBytesPerClass / (limbs * 8);
}

/// Installs the cache as GMP's memory functions. Returns true when this call installed it;
/// false when it was installed already, when the environment sets POLYCONE_GMP_CACHE=0 (for
/// Valgrind, or to compare), or in a build under AddressSanitizer (which then keeps seeing
/// every block's life). Not thread-safe: call it once, before any thread.
bool use_gmp_block_cache();

/// Whether the cache is installed.
bool gmp_block_cache_installed();

/// The calling thread's cache, for tests and benchmarks.
struct GmpBlockCacheCounts {
  std::size_t reused = 0;  ///< blocks handed out from the thread's lists
  std::size_t fresh = 0;   ///< small blocks taken from malloc (the lists were empty)
  std::size_t cached = 0;  ///< blocks on the thread's lists now
};
GmpBlockCacheCounts gmp_block_cache_counts();

}  // namespace polycone
