// CGAL 5.5 reads a file's content into a polygon soup; our own checks of what
// it returned.
#pragma once
#include <optional>
#include <string>

#include "io/format.h"
#include "io/guard.h"
#include "io/soup.h"

namespace hvsa::io {

/// Runs the CGAL reader of `format` on `content`, which it borrows (moved
/// into the stream and back, so it is never copied). False when CGAL fails or
/// throws (std::bad_alloc is passed on).
bool read_soup(Format format, std::string& content, Soup& soup);

/// Finite coordinates, indices in range, >= 3 vertices per polygon, at least
/// one polygon.
std::optional<Problem> check_soup(const Soup& soup, Format format);

}  // namespace hvsa::io
