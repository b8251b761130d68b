// PNG encoding and decoding in memory (libpng's simplified API), so that
// pictures can be written atomically and checked in tests.
#pragma once
#include <string>

#include "render.h"

namespace hvsa::cli {

/// The bytes of an 8-bit RGB PNG. \throw InputError if libpng fails.
std::string encode_png(const Image& image);

/// Decodes a PNG to 8-bit RGB. \throw InputError "WHAT: problem" on garbled data.
Image decode_png(const std::string& bytes, const std::string& what = "PNG");

}  // namespace hvsa::cli
