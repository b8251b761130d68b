// Writing a bench's report or mesh: to a temporary file, then renamed, so an
// interrupted run leaves no half file.
#pragma once
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace bench {

inline void write_text_file(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    if (!out) throw std::runtime_error(path + ": cannot write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": cannot rename " + tmp);
}

}  // namespace bench
