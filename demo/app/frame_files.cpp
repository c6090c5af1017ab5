#include "app/frame_files.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "postfx/image.hpp"
#include "postfx/support/image_io.hpp"

namespace postfx::demo {

Status writePfm(const std::string& path, uint32_t width, uint32_t height, const std::vector<float>& rgba,
                int channels) {
  if (rgba.size() != size_t(width) * height * 4 || (channels != 1 && channels != 3))
    return makeError(ErrorCode::InvalidArgument, "writePfm: bad image size or channel count", {path, 0, 0});
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return makeError(ErrorCode::FileNotFound, "cannot create '" + path + "'", {path, 0, 0});
  std::fprintf(f, "%s\n%u %u\n-1.0\n", channels == 3 ? "PF" : "Pf", width, height);
  std::vector<float> row(size_t(width) * channels);
  bool ok = true;
  for (uint32_t y = height; y-- > 0 && ok;) {
    for (uint32_t x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) row[size_t(x) * channels + c] = rgba[(size_t(y) * width + x) * 4 + c];
    ok = std::fwrite(row.data(), sizeof(float), row.size(), f) == row.size();
  }
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) return makeError(ErrorCode::BackendError, "writing '" + path + "' failed", {path, 0, 0});
  return okStatus();
}

Status writePngRgba8(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba) {
  Image image(width, height, Format::RGBA8_SRGB);
  if (rgba.size() != image.bytes.size())
    return makeError(ErrorCode::InvalidArgument, "writePngRgba8: bad image size", {path, 0, 0});
  image.bytes = rgba;
  return support::savePng(path, image);
}

ContactSheet::ContactSheet(uint32_t frameWidth, uint32_t frameHeight, uint32_t columns, uint32_t maxWidth)
    : frameWidth_(frameWidth), frameHeight_(frameHeight), columns_(std::max(columns, 1u)) {
  factor_ = 1;
  while (frameWidth_ / factor_ * columns_ > maxWidth && frameWidth_ / (factor_ * 2) >= 1 &&
         frameHeight_ / (factor_ * 2) >= 1)
    factor_ *= 2;
  thumbWidth_ = std::max(frameWidth_ / factor_, 1u);
  thumbHeight_ = std::max(frameHeight_ / factor_, 1u);
}

void ContactSheet::add(const std::vector<uint8_t>& rgba8) {
  std::vector<uint8_t> thumb(size_t(thumbWidth_) * thumbHeight_ * 4);
  for (uint32_t y = 0; y < thumbHeight_; ++y)
    for (uint32_t x = 0; x < thumbWidth_; ++x)
      for (int c = 0; c < 4; ++c) {
        uint32_t sum = 0, n = 0;
        for (uint32_t dy = 0; dy < factor_; ++dy)
          for (uint32_t dx = 0; dx < factor_; ++dx) {
            const uint32_t sx = std::min(x * factor_ + dx, frameWidth_ - 1);
            const uint32_t sy = std::min(y * factor_ + dy, frameHeight_ - 1);
            sum += rgba8[(size_t(sy) * frameWidth_ + sx) * 4 + c], ++n;
          }
        thumb[(size_t(y) * thumbWidth_ + x) * 4 + c] = uint8_t((sum + n / 2) / n);
      }
  thumbs_.push_back(std::move(thumb));
}

Status ContactSheet::write(const std::string& path) const {
  if (thumbs_.empty()) return makeError(ErrorCode::InvalidArgument, "contact sheet: no frames", {path, 0, 0});
  const uint32_t cols = std::min<uint32_t>(columns_, uint32_t(thumbs_.size()));
  const uint32_t rows = uint32_t((thumbs_.size() + cols - 1) / cols);
  const uint32_t gap = 4;
  const uint32_t w = cols * thumbWidth_ + (cols + 1) * gap, h = rows * thumbHeight_ + (rows + 1) * gap;
  std::vector<uint8_t> sheet(size_t(w) * h * 4, 32);
  for (size_t i = 3; i < sheet.size(); i += 4) sheet[i] = 255;
  for (size_t t = 0; t < thumbs_.size(); ++t) {
    const uint32_t ox = gap + uint32_t(t % cols) * (thumbWidth_ + gap);
    const uint32_t oy = gap + uint32_t(t / cols) * (thumbHeight_ + gap);
    for (uint32_t y = 0; y < thumbHeight_; ++y)
      std::copy_n(&thumbs_[t][size_t(y) * thumbWidth_ * 4], size_t(thumbWidth_) * 4,
                  &sheet[(size_t(oy + y) * w + ox) * 4]);
  }
  return writePngRgba8(path, w, h, sheet);
}

}  // namespace postfx::demo
