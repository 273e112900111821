#pragma once
// GoogleTest support for GPU tests: a validated device on lavapipe (or INK_DEVICE), and a check
// that no validation warning or error was reported, including during teardown.

#include <ink/gpu/device.hpp>
#include <ink/gpu/vulkan/context.hpp>

#include <gtest/gtest.h>

#include <memory>

namespace ink::test {

/// Creates a Device with the validation layer on; every test fails on any validation message.
class GpuTest : public ::testing::Test {
  protected:
    void SetUp() override {
        m_before = gpu::Context::process_validation_counts().total();
        gpu::DeviceOptions options;
        options.validation = true;
        options.pipeline_cache = "none";
        auto device = gpu::Device::create(options);
        if (!device) {
            GTEST_SKIP() << "no Vulkan device: " << device.error().message;
        }
        m_device = std::move(*device);
    }
    void TearDown() override {
        m_device.reset();
        EXPECT_EQ(gpu::Context::process_validation_counts().total(), m_before)
            << "validation layer reported warnings or errors (see log above)";
    }
    gpu::Device& device() { return *m_device; }

    std::unique_ptr<gpu::Device> m_device;
    std::uint32_t m_before = 0;
};

} // namespace ink::test
