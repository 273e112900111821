// Pipelines from PipelineDesc: one VkPipeline per distinct description, compiled through a
// VkPipelineCache that is loaded from and saved to disk between runs.
#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/core/paths.hpp>
#include <ink/gpu/device.hpp>
#include <ink/gpu/vulkan/device_impl.hpp>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

namespace ink::gpu {
namespace {

std::filesystem::path default_cache_dir() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
        return std::filesystem::path(xdg) / "inkwell";
    }
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
        return std::filesystem::path(home) / ".cache" / "inkwell";
    }
    return {};
}

VkCullModeFlags to_vk(CullMode c) {
    switch (c) {
    case CullMode::None:
        return VK_CULL_MODE_NONE;
    case CullMode::Back:
        return VK_CULL_MODE_BACK_BIT;
    case CullMode::Front:
        return VK_CULL_MODE_FRONT_BIT;
    }
    return VK_CULL_MODE_NONE;
}

VkCompareOp to_vk(CompareOp c) {
    switch (c) {
    case CompareOp::Less:
        return VK_COMPARE_OP_LESS;
    case CompareOp::LessOrEqual:
        return VK_COMPARE_OP_LESS_OR_EQUAL;
    case CompareOp::Greater:
        return VK_COMPARE_OP_GREATER;
    case CompareOp::Always:
        return VK_COMPARE_OP_ALWAYS;
    }
    return VK_COMPARE_OP_LESS;
}

} // namespace

void DeviceImpl::load_pipeline_cache() {
    if (pipeline_cache_path.empty()) {
        auto dir = default_cache_dir();
        if (!dir.empty()) {
            const auto& p = context->properties();
            char name[96];
            std::snprintf(name, sizeof(name), "pipelines-%04x-%04x.bin", p.vendorID, p.deviceID);
            pipeline_cache_path = dir / name;
        }
    } else if (pipeline_cache_path == "none") {
        pipeline_cache_path.clear();
    }
    std::vector<char> data;
    if (!pipeline_cache_path.empty()) {
        std::ifstream in(pipeline_cache_path, std::ios::binary);
        if (in) {
            data.assign(std::istreambuf_iterator<char>(in), {});
        }
    }
    // Only hand the driver data whose header names this exact device and driver build.
    const auto& p = context->properties();
    if (data.size() >= 16 + VK_UUID_SIZE) {
        std::uint32_t header[4];
        std::memcpy(header, data.data(), sizeof(header));
        const bool match = header[0] >= 16 + VK_UUID_SIZE &&
                           header[1] == VK_PIPELINE_CACHE_HEADER_VERSION_ONE &&
                           header[2] == p.vendorID && header[3] == p.deviceID &&
                           std::memcmp(data.data() + 16, p.pipelineCacheUUID, VK_UUID_SIZE) == 0;
        if (!match) {
            log::info("gpu", "pipeline cache {} is for another device or driver; ignored",
                      pipeline_cache_path.string());
            data.clear();
        }
    } else {
        data.clear();
    }
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    info.initialDataSize = data.size();
    info.pInitialData = data.empty() ? nullptr : data.data();
    VkPipelineCache cache = VK_NULL_HANDLE;
    if (vkCreatePipelineCache(device, &info, nullptr, &cache) != VK_SUCCESS) {
        info.initialDataSize = 0;
        info.pInitialData = nullptr;
        INK_VK_CHECK(vkCreatePipelineCache(device, &info, nullptr, &cache));
    }
    pipeline_cache = OwnedPipelineCache(device, cache);
    if (!data.empty()) {
        log::debug("gpu", "pipeline cache loaded: {} bytes from {}", data.size(),
                   pipeline_cache_path.string());
    }
}

void DeviceImpl::save_pipeline_cache() const {
    if (!pipeline_cache || pipeline_cache_path.empty() || pipelines_created == 0) {
        return;
    }
    std::size_t size = 0;
    if (vkGetPipelineCacheData(device, pipeline_cache.get(), &size, nullptr) != VK_SUCCESS) {
        return;
    }
    std::vector<char> data(size);
    if (vkGetPipelineCacheData(device, pipeline_cache.get(), &size, data.data()) != VK_SUCCESS) {
        return;
    }
    std::error_code ec;
    std::filesystem::create_directories(pipeline_cache_path.parent_path(), ec);
    // Write then rename, so a crash never leaves a truncated cache behind.
    auto tmp = pipeline_cache_path;
    tmp += ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) {
            log::debug("gpu", "cannot write pipeline cache {}", tmp.string());
            return;
        }
        out.write(data.data(), static_cast<std::streamsize>(size));
        if (!out) {
            return;
        }
    }
    std::filesystem::rename(tmp, pipeline_cache_path, ec);
}

Result<VkShaderModule> DeviceImpl::shader_module(const std::string& name) {
    if (auto it = shader_modules.find(name); it != shader_modules.end()) {
        return it->second.get();
    }
    const auto path = shader_dir() / name;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return error(ErrorKind::NotFound, path.string() + ": shader not found (build the project, "
                                                          "or set INK_SHADER_DIR)");
    }
    std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
    if (bytes.empty() || bytes.size() % 4 != 0) {
        return error(ErrorKind::InvalidInput, path.string() + ": not a SPIR-V file");
    }
    std::vector<std::uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    if (words[0] != 0x07230203u) {
        return error(ErrorKind::InvalidInput, path.string() + ": bad SPIR-V magic number");
    }
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = bytes.size();
    info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    INK_VK_TRY(vkCreateShaderModule(device, &info, nullptr, &module));
    shader_modules.emplace(name, OwnedShaderModule(device, module));
    return module;
}

Result<PipelineId> Device::create_pipeline(const PipelineDesc& desc) {
    DeviceImpl& d = *m_impl;
    const std::uint64_t key = hash(desc);
    if (auto it = d.pipeline_by_hash.find(key); it != d.pipeline_by_hash.end()) {
        return it->second;
    }
    auto vs = d.shader_module(desc.vertex_shader);
    if (!vs) {
        return vs.error();
    }
    auto fs = d.shader_module(desc.fragment_shader);
    if (!fs) {
        return fs.error();
    }

    std::vector<VkSpecializationMapEntry> entries;
    std::vector<std::uint32_t> values;
    for (const SpecConstant& c : desc.spec_constants) {
        entries.push_back({c.id, static_cast<std::uint32_t>(values.size() * 4), 4});
        values.push_back(c.value);
    }
    VkSpecializationInfo spec{static_cast<std::uint32_t>(entries.size()), entries.data(),
                              values.size() * 4, values.data()};
    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = *vs;
    stages[0].pName = "main";
    stages[0].pSpecializationInfo = entries.empty() ? nullptr : &spec;
    stages[1] = stages[0];
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = *fs;

    VkVertexInputBindingDescription binding{0, 0, VK_VERTEX_INPUT_RATE_VERTEX};
    std::vector<VkVertexInputAttributeDescription> attributes;
    switch (desc.vertex_layout) {
    case VertexLayout::None:
        break;
    case VertexLayout::Mesh:
        binding.stride = 44;
        attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12},
                      {2, 0, VK_FORMAT_R32G32B32_SFLOAT, 24},
                      {3, 0, VK_FORMAT_R32G32_SFLOAT, 36}};
        break;
    case VertexLayout::MeshSurface:
        binding.stride = 44;
        attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12},
                      {3, 0, VK_FORMAT_R32G32_SFLOAT, 36}};
        break;
    case VertexLayout::MeshPositionNormal:
        binding.stride = 44;
        attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12}};
        break;
    case VertexLayout::Hud:
        binding.stride = 20;
        attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, 0},
                      {1, 0, VK_FORMAT_R32G32_SFLOAT, 8},
                      {2, 0, VK_FORMAT_R8G8B8A8_UNORM, 16}};
        break;
    }
    VkPipelineVertexInputStateCreateInfo vertex{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    if (desc.vertex_layout != VertexLayout::None) {
        vertex.vertexBindingDescriptionCount = 1;
        vertex.pVertexBindingDescriptions = &binding;
        vertex.vertexAttributeDescriptionCount = static_cast<std::uint32_t>(attributes.size());
        vertex.pVertexAttributeDescriptions = attributes.data();
    }
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = to_vk(desc.cull);
    raster.frontFace = desc.front_face == FrontFace::CounterClockwise
                           ? VK_FRONT_FACE_COUNTER_CLOCKWISE
                           : VK_FRONT_FACE_CLOCKWISE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{
        VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = desc.depth_test ? VK_TRUE : VK_FALSE;
    depth.depthWriteEnable = desc.depth_write ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = to_vk(desc.depth_compare);

    INK_CHECK(desc.color_count <= MAX_COLOR_TARGETS, "too many colour targets");
    VkPipelineColorBlendAttachmentState blend[MAX_COLOR_TARGETS]{};
    VkFormat formats[MAX_COLOR_TARGETS]{};
    for (std::uint32_t i = 0; i < desc.color_count; ++i) {
        formats[i] = to_vk(desc.color_formats[i]);
        VkPipelineColorBlendAttachmentState& b = blend[i];
        b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                           VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
        const bool integer = is_integer(desc.color_formats[i]);
        // Without independentBlend every attachment must blend alike: such a device draws
        // blended objects opaque rather than failing.
        const bool can_blend = d.context->independent_blend() || desc.color_count == 1;
        if (desc.blend[i] != BlendMode::Opaque && !integer && can_blend) {
            b.blendEnable = VK_TRUE;
            b.srcColorBlendFactor =
                desc.blend[i] == BlendMode::Alpha ? VK_BLEND_FACTOR_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
            b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
            b.colorBlendOp = VK_BLEND_OP_ADD;
            b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
            b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
            b.alphaBlendOp = VK_BLEND_OP_ADD;
        }
    }
    VkPipelineColorBlendStateCreateInfo color{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    color.attachmentCount = desc.color_count;
    color.pAttachments = blend;
    const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamic_states;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = desc.color_count;
    rendering.pColorAttachmentFormats = formats;
    rendering.depthAttachmentFormat = to_vk(desc.depth_format);

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertex;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &color;
    info.pDynamicState = &dynamic;
    info.layout = d.pipeline_layout.get();
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (VkResult r = vkCreateGraphicsPipelines(d.device, d.pipeline_cache.get(), 1, &info, nullptr,
                                               &pipeline);
        r != VK_SUCCESS) {
        return vk_error(r, "vkCreateGraphicsPipelines(" + desc.name + ")");
    }
    ++d.pipelines_created;
    d.context->set_name(VK_OBJECT_TYPE_PIPELINE, pipeline, desc.name);
    PipelineId id = d.pipelines.add(PipelineSlot{pipeline, key});
    d.pipeline_by_hash.emplace(key, id);
    return id;
}

} // namespace ink::gpu
