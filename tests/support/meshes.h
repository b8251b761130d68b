// Real meshes for tests: CGAL's data set (unpacked by the set-up) and the
// developer set in ../shared. A test that needs a missing mesh fails and says
// where it looked; it never passes silently.
#pragma once
#include <string>

#include "hvsa/mesh.h"

namespace hvsa::test {

/// Path of a mesh by file name, searched in CGAL's data set then ../shared.
/// Returns "" when it is in neither.
std::string find_mesh(const std::string& file_name);

/// Where find_mesh looked, for failure messages.
std::string mesh_search_path();

}  // namespace hvsa::test
