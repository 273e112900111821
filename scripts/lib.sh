# Shared by scripts/*: repository root, runtime dir, display detection.
INK_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export INK_ROOT

# Vulkan WSI and Xvfb want a private runtime dir; CI machines often have none.
if [ -z "${XDG_RUNTIME_DIR:-}" ] || [ ! -d "${XDG_RUNTIME_DIR}" ]; then
    XDG_RUNTIME_DIR="$(mktemp -d /tmp/inkwell-runtime.XXXXXX)"
    chmod 700 "$XDG_RUNTIME_DIR"
    export XDG_RUNTIME_DIR
fi

ink_has_display() {
    [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]
}

ink_jobs() {
    nproc 2>/dev/null || echo 2
}
