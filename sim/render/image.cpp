// PNG writing and reading with libpng. libpng reports errors by longjmp; the functions that
// call it hold only plain C data, so no C++ destructor is skipped.

#include "render/image.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace graspsim::render {
namespace {

struct PngError {
  char message[256] = "";
};

void onPngError(png_structp png, png_const_charp msg) {
  auto* e = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(e->message, sizeof e->message, "%s", msg);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}  // libraries don't print

// Encodes `height` rows of `width` RGBA pixels to f. Returns false with err filled on failure.
bool encodePng(std::FILE* f, int width, int height, png_bytepp rows, int level, bool keep_alpha, PngError* err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, err, onPngError, onPngWarning);
  if (!png) {
    std::snprintf(err->message, sizeof err->message, "libpng: out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(err->message, sizeof err->message, "libpng: out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_compression_level(png, level);
  // One fixed filter: on a 640x480 frame of the drawer scene at level 1, UP gave 28 kB in 5.5 ms,
  // libpng's adaptive choice (all filters) 28 kB in 21.5 ms, no filter 30 kB in 4.9 ms.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               keep_alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
               PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  if (!keep_alpha) png_set_filler(png, 0, PNG_FILLER_AFTER);  // input rows carry a 4th byte to drop
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Decodes f into *out (8-bit RGBA); returns false with err filled on failure.
bool decodePng(std::FILE* f, png_uint_32* width, png_uint_32* height, std::vector<std::uint8_t>* out, PngError* err) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, err, onPngError, onPngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  *width = png_get_image_width(png, info);
  *height = png_get_image_height(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != 4 * static_cast<std::size_t>(*width)) png_error(png, "unexpected row size");
  out->resize(4 * static_cast<std::size_t>(*width) * *height);
  for (png_uint_32 y = 0; y < *height; ++y) png_read_row(png, out->data() + 4 * static_cast<std::size_t>(*width) * y, nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void writePng(const Image& image, const std::string& path, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != 4 * static_cast<std::size_t>(image.width) * image.height)
    throw Error(path, "cannot write an empty or inconsistent image (" + std::to_string(image.width) + "x" +
                          std::to_string(image.height) + ", " + std::to_string(image.rgba.size()) + " bytes)");
  if (options.compression_level < 0 || options.compression_level > 9)
    throw Error(path, "PNG compression level must be 0-9, got " + std::to_string(options.compression_level));
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y)
    rows[y] = const_cast<png_bytep>(image.rgba.data() + 4 * static_cast<std::size_t>(image.width) * y);

  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw Error(path, std::string("cannot open for writing: ") + std::strerror(errno));
  PngError err;
  const bool ok = encodePng(f, image.width, image.height, rows.data(), options.compression_level, options.keep_alpha, &err);
  const bool io_error = std::ferror(f) != 0;
  const bool closed = std::fclose(f) == 0;
  if (!ok) throw Error(path, std::string("PNG encoding failed: ") + err.message);
  if (io_error || !closed) throw Error(path, "write error (disk full?)");
}

Image readPng(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  png_uint_32 w = 0, h = 0;
  std::vector<std::uint8_t> data;
  PngError err;
  const bool ok = decodePng(f, &w, &h, &data, &err);
  std::fclose(f);
  if (!ok) throw Error(path, std::string("not a readable PNG: ") + err.message);
  Image img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.rgba = std::move(data);
  return img;
}

}  // namespace graspsim::render
