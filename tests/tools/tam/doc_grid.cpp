// tam-doc-grid TAM_DIR OUT.png: writes the image grid of a TAM folder (tones across, levels
// down, native sizes) for docs/tam.md. A helper, not a test.
#include <ink/tam/tam.hpp>

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: tam-doc-grid TAM_DIR OUT.png\n");
        return 2;
    }
    auto tam = ink::tam::load_tam(argv[1]);
    if (!tam) {
        std::fprintf(stderr, "tam-doc-grid: %s\n", tam.error().message.c_str());
        return tam.error().exit_code();
    }
    if (auto r = ink::tam::write_png(argv[2], ink::tam::compose_grid(*tam)); !r) {
        std::fprintf(stderr, "tam-doc-grid: %s\n", r.error().message.c_str());
        return r.error().exit_code();
    }
    return 0;
}
