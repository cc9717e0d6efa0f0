# Sourced by the scripts: a quiet, private environment for the Vulkan loader and lavapipe.
# The loader warns when XDG_RUNTIME_DIR is unset or shared; give it a private one.
if [ -z "${XDG_RUNTIME_DIR:-}" ] || [ ! -w "${XDG_RUNTIME_DIR}" ]; then
  export XDG_RUNTIME_DIR="${TMPDIR:-/tmp}/wrinkle-runtime-$(id -u)"
  mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
fi
