// Diagnostic, not part of the engine: an LD_PRELOAD allocator that puts every allocation of
// 64 KiB or more in its own mmap, starting at a chosen offset within its first page, to test
// whether the relative placement of the per-particle arrays (4K aliasing, cache-set conflicts)
// moves the engine's speed (bench/README.md, "allocation placement": it does not).
//   gcc -O2 -shared -fPIC bench/diag/stagger_alloc.c -o /tmp/libstagger.so
//   LD_PRELOAD=/tmp/libstagger.so STAGGER_MODE=1 regolith_bench --n 20000 --threads 1 ...
// STAGGER_MODE: 0 every array at offset 64; 1 offsets 64 + 256 k (k = 0..14, in turn);
// 2 offsets 64 + 320 k (k = 0..11). STAGGER_LOG=1 prints each large allocation's size.
#define _GNU_SOURCE
#include <malloc.h>
#include <stdio.h>
#include <unistd.h>
extern void* __libc_malloc(size_t); extern void __libc_free(void*); extern void* __libc_calloc(size_t,size_t); extern void* __libc_realloc(void*,size_t); extern void* __libc_memalign(size_t,size_t);
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <stdatomic.h>
static const uint64_t MAGIC = 0x5747a66e12345678ull;
static atomic_uint counter;
static size_t big = 65536;
static int mode = -1;  // 0: constant offset 64, 1: stagger 256*k, 2: stagger prime 320*k
static void init(void) {
  if (mode >= 0) return;
  const char* m = getenv("STAGGER_MODE");
  mode = m ? atoi(m) : 1;
}
static void* grab(size_t n, size_t align) {
  init();
  unsigned c = atomic_fetch_add(&counter, 1);
  if (getenv("STAGGER_LOG")) { char b[64]; int k = snprintf(b, 64, "A %zu\n", n); write(2, b, k); }
  size_t off;
  if (mode == 0) off = 64;
  else if (mode == 1) off = 64 + (c % 15) * 256;
  else off = 64 + (c % 12) * 320;
  if (align > 64) off = (off + align - 1) / align * align;
  size_t len = n + off + 4096;
  len = (len + 4095) & ~(size_t)4095;
  char* base = mmap(0, len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (base == MAP_FAILED) return 0;
  char* p = base + off;
  ((uint64_t*)p)[-1] = MAGIC;
  ((uint64_t*)p)[-2] = (uint64_t)base;
  ((uint64_t*)p)[-3] = len;
  ((uint64_t*)p)[-4] = n;
  return p;
}
static int mine(void* p) { return p && (((uintptr_t)p) & 4095) >= 32 && ((uint64_t*)p)[-1] == MAGIC; }
void* malloc(size_t n) {
  if (n >= big) return grab(n, 16);
  return __libc_malloc(n);
}
void free(void* p) {
  if (!p) return;
  if (mine(p)) { ((uint64_t*)p)[-1] = 0; munmap((void*)((uint64_t*)p)[-2], ((uint64_t*)p)[-3]); return; }
  __libc_free(p);
}
void* calloc(size_t a, size_t b) {
  if (a * b >= big) return grab(a * b, 16);  // mmap is zeroed
  return __libc_calloc(a, b);
}
void* realloc(void* p, size_t n) {
  if (mine(p)) {
    size_t old = ((uint64_t*)p)[-4];
    void* q = malloc(n);
    memcpy(q, p, old < n ? old : n);
    free(p);
    return q;
  }
  if (n >= big) { void* q = grab(n, 16); if (p) { size_t old = malloc_usable_size(p); memcpy(q, p, old < n ? old : n); free(p);} return q; }
  return __libc_realloc(p, n);
}
void* aligned_alloc(size_t a, size_t n) {
  if (n >= big && a <= 2048) return grab(n, a);
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, size_t a, size_t n) {
  if (n >= big && a <= 2048) { *out = grab(n, a); return *out ? 0 : 12; }
  *out = __libc_memalign(a, n); return *out ? 0 : 12;
}
void* memalign(size_t a, size_t n) { if (n >= big && a <= 2048) return grab(n, a); return __libc_memalign(a, n); }
