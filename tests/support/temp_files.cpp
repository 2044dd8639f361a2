#include "temp_files.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace boomrt::test {

std::string unique_temp(const std::string& name) {
  static int calls = 0;
  return ::testing::TempDir() + "/boomrt_" + std::to_string(::getpid()) + "_" + std::to_string(++calls) + "_" + name;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = unique_temp(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace boomrt::test
