#include "rbfnav/world/occupancy_image.hpp"

#include <png.h>

#include <cctype>
#include <cstring>

#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/base/error.hpp"

namespace rbfnav {

namespace {

// PGM header tokens: whitespace separated, '#' comments to end of line.
struct PgmReader {
  const std::string& path;
  const std::string& data;
  std::size_t pos = 0;

  long token(const char* what) {
    while (pos < data.size()) {
      if (data[pos] == '#') {
        while (pos < data.size() && data[pos] != '\n') ++pos;
      } else if (std::isspace(static_cast<unsigned char>(data[pos]))) {
        ++pos;
      } else {
        break;
      }
    }
    long v = 0;
    std::size_t digits = 0;
    while (pos < data.size() && std::isdigit(static_cast<unsigned char>(data[pos])) && digits < 9) {
      v = v * 10 + (data[pos++] - '0');
      ++digits;
    }
    if (digits == 0) throw InputError(path, 0, std::string("malformed PGM: expected ") + what);
    return v;
  }
};

void check_image_size(const std::string& path, const char* kind, long width, long height) {
  if (static_cast<double>(width) * static_cast<double>(height) > static_cast<double>(kMaxImagePixels))
    throw InputError(path, 0, std::string(kind) + " of " + std::to_string(width) + " x " + std::to_string(height) +
                                  " pixels: more than the " + std::to_string(kMaxImagePixels) +
                                  " (2^28) a map image may have");
}

OccupancyImage read_pgm(const std::string& path, const std::string& data) {
  const bool binary = data[1] == '5';
  PgmReader r{path, data, 2};
  OccupancyImage img;
  img.width = static_cast<int>(r.token("the width"));
  img.height = static_cast<int>(r.token("the height"));
  const long maxval = r.token("the maximum grey value");
  if (img.width <= 0 || img.height <= 0 || maxval <= 0 || maxval > 65535)
    throw InputError(path, 0, "malformed PGM: width, height and maximum value must be positive (maximum <= 65535)");
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  check_image_size(path, "PGM", img.width, img.height);
  // The pixels must fit in what is left of the file, before they are
  // allocated (a 6 KB file declaring 100000000 x 20 pixels is refused here).
  const std::size_t left = data.size() - std::min(data.size(), r.pos + (binary ? 1 : 0));
  const std::size_t bytes = binary ? (maxval < 256 ? 1 : 2) : 0;
  if (binary ? left < n * bytes : left + 1 < 2 * n)  // ASCII: a digit and a separator per value
    throw InputError(path, 0, "truncated PGM: " + std::to_string(left) + " bytes of pixels cannot hold " +
                                  std::to_string(img.width) + " x " + std::to_string(img.height) + " values");
  img.value.resize(n);
  img.alpha.assign(n, 255);
  auto scale = [&](long v) -> std::uint8_t {
    if (v > maxval) throw InputError(path, 0, "malformed PGM: a pixel exceeds the maximum value " + std::to_string(maxval));
    return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
  };
  if (binary) {
    ++r.pos;  // the single whitespace after maxval
    const auto* p = reinterpret_cast<const unsigned char*>(data.data() + r.pos);
    for (std::size_t k = 0; k < n; ++k)
      img.value[k] = scale(bytes == 1 ? p[k] : (long{p[2 * k]} << 8) | p[2 * k + 1]);
  } else {
    for (std::size_t k = 0; k < n; ++k) img.value[k] = scale(r.token("a pixel value"));
  }
  return img;
}

OccupancyImage read_png(const std::string& path, const std::string& data) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, data.data(), data.size()))
    throw InputError(path, 0, std::string("unreadable PNG: ") + image.message);
  try {
    check_image_size(path, "PNG", static_cast<long>(image.width), static_cast<long>(image.height));
  } catch (...) {
    png_image_free(&image);
    throw;
  }
  image.format = PNG_FORMAT_RGBA;
  std::vector<png_byte> rgba(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr)) {
    const std::string message = image.message;
    png_image_free(&image);
    throw InputError(path, 0, "unreadable PNG: " + message);
  }
  OccupancyImage img;
  img.width = static_cast<int>(image.width);
  img.height = static_cast<int>(image.height);
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  img.value.resize(n);
  img.alpha.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const png_byte* px = &rgba[4 * k];
    img.value[k] = static_cast<std::uint8_t>((px[0] + px[1] + px[2]) / 3);
    img.alpha[k] = px[3];
  }
  return img;
}

}  // namespace

OccupancyImage read_occupancy_image(const std::string& path) {
  const std::string data = read_file(path);
  if (data.size() >= 2 && data[0] == 'P' && (data[1] == '5' || data[1] == '2')) return read_pgm(path, data);
  if (data.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(data.data()), 0, 8) == 0)
    return read_png(path, data);
  throw InputError(path, 0, "not a PGM (P5 or P2) or PNG image");
}

}  // namespace rbfnav
