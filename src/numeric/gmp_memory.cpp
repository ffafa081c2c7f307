#include "polycone/numeric/gmp_memory.hpp"

#include <gmp.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>

namespace polycone {

namespace {

// Under AddressSanitizer GMP keeps its own functions, so that every block's life is seen.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

constexpr std::size_t kLimb = 8;
constexpr std::size_t kClasses = kGmpCachedBytes / kLimb;

// gmp_cached_blocks_per_class by class, read on every free
constexpr auto kBlocksPerClass = [] {
  std::array<std::size_t, kClasses> n{};
  for (std::size_t c = 0; c < kClasses; ++c) n[c] = gmp_cached_blocks_per_class(c + 1);
  return n;
}();

using AllocateFn = void* (*)(std::size_t);
using ReallocateFn = void* (*)(void*, std::size_t, std::size_t);
using FreeFn = void (*)(void*, std::size_t);

// GMP's functions before the cache (set once, before any thread, then only read).
AllocateFn previous_allocate = nullptr;
ReallocateFn previous_reallocate = nullptr;
FreeFn previous_free = nullptr;
bool installed = false;

// A free block's first word links it to the next one on its list.
struct FreeBlock {
  FreeBlock* next;
};

// One thread's lists: trivially destructible, so that reaching it costs a TLS offset and no
// guard. The Flush object below empties it when the thread ends; past that (a thread_local
// or static destructor that frees a number later), `closed` sends every block to malloc.
struct Lists {
  FreeBlock* head[kClasses];
  std::size_t count[kClasses];
  std::size_t reused, fresh;
  bool flush_registered, closed;
};
thread_local Lists lists{};

void flush(Lists& l) {
  for (std::size_t c = 0; c < kClasses; ++c) {
    while (FreeBlock* b = l.head[c]) {
      l.head[c] = b->next;
      previous_free(b, (c + 1) * kLimb);
    }
    l.count[c] = 0;
  }
}

struct Flush {
  Flush() = default;
  Flush(const Flush&) = delete;
  Flush& operator=(const Flush&) = delete;
  ~Flush() {
    lists.closed = true;
    flush(lists);
  }
};

// The class of a small block: 0 for 1-8 bytes, ..., kClasses - 1 for 57-64.
std::size_t size_class(std::size_t bytes) { return bytes == 0 ? 0 : (bytes - 1) / kLimb; }

void* allocate(std::size_t bytes) {
  if (bytes > kGmpCachedBytes) return previous_allocate(bytes);
  const std::size_t c = size_class(bytes);
  Lists& l = lists;
  if (FreeBlock* b = l.head[c]) {
    l.head[c] = b->next;
    --l.count[c];
    ++l.reused;
    return b;
  }
  ++l.fresh;
  return previous_allocate((c + 1) * kLimb);
}

void release(void* p, std::size_t bytes) {
  if (bytes > kGmpCachedBytes) {
    previous_free(p, bytes);
    return;
  }
  const std::size_t c = size_class(bytes);
  Lists& l = lists;
  if (l.closed || l.count[c] >= kBlocksPerClass[c]) {
    previous_free(p, (c + 1) * kLimb);
    return;
  }
  if (!l.flush_registered) {
    l.flush_registered = true;
    static thread_local Flush at_exit;  // constructed here, once per thread
    (void)at_exit;
  }
  auto* b = static_cast<FreeBlock*>(p);
  b->next = l.head[c];
  l.head[c] = b;
  ++l.count[c];
}

void* reallocate(void* p, std::size_t old_bytes, std::size_t new_bytes) {
  if (old_bytes > kGmpCachedBytes && new_bytes > kGmpCachedBytes)
    return previous_reallocate(p, old_bytes, new_bytes);
  if (old_bytes <= kGmpCachedBytes && new_bytes <= kGmpCachedBytes &&
      size_class(old_bytes) == size_class(new_bytes))
    return p;  // the block is that class's size already
  void* q = allocate(new_bytes);
  std::memcpy(q, p, std::min(old_bytes, new_bytes));
  release(p, old_bytes);
  return q;
}

}  // namespace

bool use_gmp_block_cache() {
  if (kSanitized || installed) return false;
  const char* setting = std::getenv("POLYCONE_GMP_CACHE");
  if (setting != nullptr && std::strcmp(setting, "0") == 0) return false;
  mp_get_memory_functions(&previous_allocate, &previous_reallocate, &previous_free);
  mp_set_memory_functions(allocate, reallocate, release);
  installed = true;
  return true;
}

bool gmp_block_cache_installed() { return installed; }

GmpBlockCacheCounts gmp_block_cache_counts() {
  GmpBlockCacheCounts counts;
  counts.reused = lists.reused;
  counts.fresh = lists.fresh;
  for (std::size_t c = 0; c < kClasses; ++c) counts.cached += lists.count[c];
  return counts;
}

}  // namespace polycone
