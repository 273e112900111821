// log_probe KIND: prints one kind of output the test harness must treat as a failure, through
// the same code that prints it for real where there is one, and exits 0. CTest runs it once per
// kind with WILL_FAIL (cmake/testing.cmake's regex must catch it) and once with "clean" output
// that must pass.
#include <ink/core/check.hpp>
#include <ink/core/log.hpp>

#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
    const char* kind = argc > 1 ? argv[1] : "";
    if (std::strcmp(kind, "asan") == 0) {
        std::fprintf(stderr, "==4242==ERROR: AddressSanitizer: heap-buffer-overflow on address "
                             "0x602000000010\n");
    } else if (std::strcmp(kind, "lsan") == 0) {
        std::fprintf(stderr, "==4242==ERROR: LeakSanitizer: detected memory leaks\n");
    } else if (std::strcmp(kind, "ubsan") == 0) {
        std::fprintf(stderr, "frame.cpp:12:7: runtime error: signed integer overflow: 2147483647 "
                             "+ 1 cannot be represented in type 'int'\n");
    } else if (std::strcmp(kind, "check") == 0) {
        // What INK_CHECK / INK_ASSERT print before aborting.
        std::fprintf(stderr, "%s\n",
                     ink::detail::check_failure_line("pool.cpp", 42, "index < size", "stale handle")
                         .c_str());
    } else if (std::strcmp(kind, "assert") == 0) {
        std::fprintf(stderr, "log_probe: probe.cpp:9: int main(): Assertion `x > 0' failed.\n");
    } else if (std::strcmp(kind, "validation-error") == 0 ||
               std::strcmp(kind, "validation-warning") == 0) {
        // What the debug messenger logs for the validation layer (framework/gpu context.cpp).
        const char* text = "Validation Error: [ VUID-VkBufferCreateInfo-size-00912 ] size is 0";
        if (kind[11] == 'e') {
            ink::log::error("vk", "{}", text);
        } else {
            ink::log::warn("vk", "{}", text);
        }
    } else if (std::strcmp(kind, "clean") == 0) {
        // Lines that look alike but are normal output.
        ink::log::info("vk-loader", "env var 'VK_INSTANCE_LAYERS' defined and adding layers");
        ink::log::warn("render", "pipeline for style 'plain' was not prewarmed");
        ink::log::info("gpu", "device: llvmpipe; 0 validation messages");
        std::printf("[ RUN      ] Check.FailedChecksAbort\n[       OK ] 3 checks passed\n");
        std::printf("the AddressSanitizer preset is INK_PRESET=asan\n");
    } else {
        std::fprintf(stderr, "log_probe: unknown kind '%s'\n", kind);
        return 1;
    }
    return 0;
}
