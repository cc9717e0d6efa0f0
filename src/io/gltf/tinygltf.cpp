// tinygltf's implementation (github.com/syoyo/tinygltf 2.7, Debian's libtinygltf-dev), compiled once, here,
// with its warnings silenced by tinygltf_config.h: the project's -Wconversion/-Wshadow flags are for our
// code, not a vendored header.
#define TINYGLTF_IMPLEMENTATION
#include "io/gltf/tinygltf_config.h"
