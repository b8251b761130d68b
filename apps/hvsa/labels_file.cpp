#include "labels_file.h"

#include <charconv>
#include <string_view>

#include "hvsa/errors.h"
#include "atomic_file.h"
#include "json_file.h"

namespace hvsa::cli {

void write_labels(const std::string& path, const std::vector<int>& labels) {
  std::string out;
  out.reserve(labels.size() * 4);
  for (int l : labels) out += std::to_string(l) + '\n';
  write_file_atomically(path, out);
}

std::vector<int> read_labels(const std::string& path, std::size_t input_faces) {
  const std::string text = read_text(path);
  std::vector<int> labels;
  labels.reserve(input_faces);
  std::size_t line = 0, begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    ++line;
    std::string_view field(text.data() + begin, end - begin);
    if (!field.empty() && field.back() == '\r') field.remove_suffix(1);
    int id = -1;
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), id);
    if (ec != std::errc() || ptr != field.data() + field.size() || id < 0)
      throw InputError(path + ":" + std::to_string(line) + ": " + quoted(std::string(field)) +
                       " is not a region id (a non-negative integer per line)");
    labels.push_back(id);
    begin = end + 1;
  }
  if (labels.size() != input_faces)
    throw InputError(path + ": " + std::to_string(labels.size()) + " labels for a mesh of " +
                     std::to_string(input_faces) + " faces (labels.txt of another mesh?)");
  return labels;
}

}  // namespace hvsa::cli
