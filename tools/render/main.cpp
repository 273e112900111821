// inkwell-render: renders one frame of a built-in mesh, a level or a glTF scene to an image.
#include "render_tool.hpp"

#include <ink/styles/builtin.hpp>
#include <ink/tools/cli.hpp>

int main(int argc, char** argv) {
    ink::render_tool::Options opt;
    CLI::App cli{"Renders one frame of a built-in mesh, a level (.json) or a glTF scene to an "
                 "image file.",
                 ink::render_tool::TOOL};
    ink::render::StyleLibrary names;
    (void)ink::styles::add_builtin_styles(names);
    ink::render_tool::add_options(cli, opt, names.name_list(", "));
    if (auto code = ink::tools::parse_cli(cli, argc, argv)) {
        return *code;
    }
    ink::render_tool::finish_options(cli, opt);
    return ink::render_tool::run(
        opt, [](ink::app::App& app) { app.add_plugin(ink::styles::BuiltinStyles{}); });
}
