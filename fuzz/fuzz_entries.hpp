// The entry points the fuzzers drive, shared with the normal tests that replay
// every committed regression input (fuzz/regressions/<target>/) through the
// same code. Each must return normally for any bytes: an error value is fine,
// a crash, a sanitizer report, an exception or a hang is a finding.
#pragma once

#include <cstddef>
#include <cstdint>

namespace postfx::fuzz {

// support::decodeImage on the bytes, named .png and .hdr in turn.
void imageEntry(const uint8_t* data, size_t size);

// cli::parseArgs on the bytes split at NUL into up to 64 arguments after "postfx".
void cliArgsEntry(const uint8_t* data, size_t size);

// parseEffectDescription on the bytes as a .pfx, then linkEffect of what
// parsed against a copy shader for every pass.
void effectEntry(const uint8_t* data, size_t size);

// parseCubeLut on the bytes as a .cube, decodePngStrip on them as a PNG strip.
void cubeEntry(const uint8_t* data, size_t size);

}  // namespace postfx::fuzz

namespace postfx::fuzz {

// demo::loadGltf on the bytes written to fuzz_input.glb (when they start
// with the "glTF" magic) or fuzz_input.gltf, in $POSTFX_FUZZ_GLTF_DIR or else
// the current folder (where a .gltf seed's external buffer files lie).
void gltfEntry(const uint8_t* data, size_t size);

}  // namespace postfx::fuzz
