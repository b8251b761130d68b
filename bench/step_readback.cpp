// What a STEP reader gets: reads OUTDIR/primitives.step back with
// OpenCASCADE's STEPControl_Reader (its default settings, the file's own
// precision) and compares each face's area on its surface with the one
// report.json gives for the face written. Prints one line:
//   faces N, read back off by more than 1e-5: M, largest relative change X
// Usage: step_readback OUTDIR
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "export/face_area.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: step_readback OUTDIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  nlohmann::json report;
  std::ifstream in(dir + "/report.json");
  if (!in) {
    std::fprintf(stderr, "%s/report.json: cannot read\n", dir.c_str());
    return 1;
  }
  in >> report;
  const auto& written = report.at("step").at("face_list");
  STEPControl_Reader reader;
  if (reader.ReadFile((dir + "/primitives.step").c_str()) != IFSelect_RetDone) {
    std::fprintf(stderr, "%s/primitives.step: OpenCASCADE cannot read it\n", dir.c_str());
    return 1;
  }
  reader.TransferRoots();
  std::size_t faces = 0, off = 0;
  double largest = 0;
  for (TopExp_Explorer e(reader.OneShape(), TopAbs_FACE); e.More(); e.Next(), ++faces) {
    if (faces >= written.size()) break;
    const double area = written[faces].at("area").get<double>();
    const double read = hvsa::step_export::face_area(TopoDS::Face(e.Current()));
    const double change = area > 0 ? std::abs(read / area - 1) : 0;
    off += change > 1e-5;  // the elementary faces are integrated to 1e-6
    largest = std::max(largest, change);
  }
  if (faces != written.size()) {
    std::printf("faces %zu read back, %zu written\n", faces, written.size());
    return 1;
  }
  std::printf("faces %zu, read back off by more than 1e-5: %zu, largest relative change %.2g\n", faces, off, largest);
  return 0;
}
