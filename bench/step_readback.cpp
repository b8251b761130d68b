// What a STEP reader gets: reads OUTDIR/primitives.step back with
// OpenCASCADE's STEPControl_Reader (its default settings, the file's own
// precision) and compares each face's area on its surface with the one
// report.json gives for the face written. Prints one line:
//   faces N, read back off by more than 1e-5: M, largest relative change X
// (a face the reader dropped counts as off).
// Usage: step_readback OUTDIR
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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
  std::vector<double> read;
  for (TopExp_Explorer e(reader.OneShape(), TopAbs_FACE); e.More(); e.Next())
    read.push_back(hvsa::step_export::face_area(TopoDS::Face(e.Current())));
  // Faces are matched in order when the counts agree; when the reader
  // dropped or merged some, each written face (largest first) to the
  // unused read face nearest in area ratio.
  std::vector<double> change(written.size(), HUGE_VAL);
  if (read.size() == written.size()) {
    for (std::size_t i = 0; i < read.size(); ++i) {
      const double area = written[i].at("area").get<double>();
      change[i] = area > 0 ? std::abs(read[i] / area - 1) : std::abs(read[i]);
    }
  } else {
    std::vector<std::size_t> order(written.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return written[x].at("area").get<double>() > written[y].at("area").get<double>();
    });
    // First the faces read back as written, then the others to what is left.
    std::vector<char> used(read.size(), 0);
    for (const double within : {1e-5, HUGE_VAL})
      for (std::size_t i : order) {
        if (std::isfinite(change[i])) continue;
        const double area = written[i].at("area").get<double>();
        std::size_t best = read.size();
        double nearest = HUGE_VAL;  // in ratio
        for (std::size_t j = 0; j < read.size(); ++j) {
          const double d = area > 0 ? std::abs(read[j] / area - 1) : std::abs(read[j]);
          if (!used[j] && d < nearest) best = j, nearest = d;
        }
        if (best == read.size() || nearest > within) continue;  // none left: a face dropped
        used[best] = 1;
        change[i] = nearest;
      }
  }
  std::size_t off = 0;
  double largest = 0;
  for (double c : change) {
    off += c > 1e-5;  // the elementary faces are integrated to 1e-6
    if (std::isfinite(c)) largest = std::max(largest, c);
  }
  std::printf("faces %zu, read back off by more than 1e-5: %zu, largest relative change %.2g", written.size(), off,
              largest);
  if (read.size() != written.size()) std::printf(" (%zu faces read back)", read.size());
  std::printf("\n");
  return 0;
}
