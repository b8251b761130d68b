// One harness per reader (HVSA_FUZZ_READER names it, see reader_inputs.h):
// the input, framed as file content, goes to the reader behind read_mesh
// (io::read_mesh_from_memory, no temporary file). On any input the reader
// either returns a valid mesh or throws hvsa::InputError; anything else
// (another exception, a crash, a sanitizer report, a hang) is a bug.
#include <cstdio>
#include <cstdlib>

#include "hvsa/errors.h"
#include "io/read_mesh.h"
#include "reader_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr hvsa::fuzz::Reader reader = hvsa::fuzz::Reader::HVSA_FUZZ_READER;
  const hvsa::fuzz::ReaderInfo& info = hvsa::fuzz::info(reader);
  std::string content = hvsa::fuzz::file_content(
      reader, std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const hvsa::Mesh mesh = hvsa::io::read_mesh_from_memory(std::move(content), info.name, info.format);
    if (const char* problem = hvsa::fuzz::mesh_problem(mesh)) {
      std::fprintf(stderr, "fuzz_%s: invalid mesh: %s\n", info.harness, problem);
      std::abort();
    }
  } catch (const hvsa::InputError&) {
  }
  return 0;
}
