// Prints, per file, the mesh read_mesh returns (vertex and face counts and a
// hash of positions, triangles, source faces) or its error message: linked
// against two builds of libhvsa.a, the outputs must be identical (see
// docs/fuzzing.md, "Same results"). Not built by CMake.
#include <cstdio>
#include <cstdint>
#include <cstring>
#include "hvsa/io.h"
#include "hvsa/errors.h"
static std::uint64_t h = 1469598103934665603ull;
static void mix(const void* p, std::size_t n) { auto c = static_cast<const unsigned char*>(p); for (std::size_t i = 0; i < n; ++i) { h ^= c[i]; h *= 1099511628211ull; } }
int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    h = 1469598103934665603ull;
    try {
      const hvsa::Mesh m = hvsa::read_mesh(argv[i]);
      for (auto& p : m.positions) mix(p.data(), 24);
      for (auto& t : m.triangles) mix(t.data(), 12);
      for (int s : m.source_face) mix(&s, 4);
      mix(&m.input_face_count, 8);
      std::printf("%s OK %zu %zu %016llx\n", argv[i], m.positions.size(), m.triangles.size(), (unsigned long long)h);
    } catch (const hvsa::InputError& e) { std::printf("%s ERR %s\n", argv[i], e.what()); }
    catch (const std::exception& e) { std::printf("%s OTHER %s\n", argv[i], e.what()); }
  }
}
