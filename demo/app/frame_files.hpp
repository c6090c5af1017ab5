// What the headless demo writes: frames as PNG, a contact sheet of them, and
// (--dump-buffers) every rendered scene buffer as PFM.
//
// PFM (Portable Float Map): "PF" (3 channels) or "Pf" (1 channel), width
// height, scale -1 (little-endian 32-bit floats), rows BOTTOM row first as the
// format defines (readers then show the image upright). Values are written
// exactly as the renderer stored them (fp16 widened to float), negatives and
// non-finite values kept:
//   depth: Pf, linear view depth (0 = nothing drawn)
//   normals: PF, view-space unit normal xyz
//   velocity: PF, x, y in pixels per frame (x right, y down) and the drawn flag
//   masks: PF, heat, glass, fire
//   color: PF, linear HDR radiance (alpha, the glow mask, dropped)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "postfx/error.hpp"

namespace postfx::demo {

// rgba: width*height*4 floats, rows top first. channels: 1 (first channel) or 3.
Status writePfm(const std::string& path, uint32_t width, uint32_t height, const std::vector<float>& rgba,
                int channels);

// RGBA8 sRGB-encoded pixels, rows top first.
Status writePngRgba8(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba);

// Frames collected into a grid (up to `columns` per row), each reduced by an
// integer factor so the sheet's width stays <= maxWidth (2x2 box average on
// the encoded values: a preview, not a measurement).
class ContactSheet {
 public:
  ContactSheet(uint32_t frameWidth, uint32_t frameHeight, uint32_t columns = 4, uint32_t maxWidth = 1280);
  void add(const std::vector<uint8_t>& rgba8);
  Status write(const std::string& path) const;
  size_t count() const { return thumbs_.size(); }

 private:
  uint32_t frameWidth_, frameHeight_, columns_, factor_, thumbWidth_, thumbHeight_;
  std::vector<std::vector<uint8_t>> thumbs_;
};

}  // namespace postfx::demo
