#include <ink/core/malloc_tuning.hpp>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ink {
namespace {
bool g_tuned = false;
}

bool tune_malloc() {
#if defined(__GLIBC__)
    const char* env = std::getenv("INK_MALLOC_TUNING");
    if (env != nullptr && std::strcmp(env, "0") == 0) {
        return false;
    }
    if (!g_tuned) {
        // 32 MiB mmap threshold: lavapipe's per-frame buffers stay in the heap.
        // 512 MiB trim threshold: freed memory is not handed back to the kernel every frame.
        bool ok = mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1;
        ok = mallopt(M_TRIM_THRESHOLD, 512 << 20) == 1 && ok;
        g_tuned = ok;
    }
#endif
    return g_tuned;
}

bool malloc_tuned() {
    return g_tuned;
}

} // namespace ink
