#pragma once
// Files a test writes for a tool and reads back: unique per process and call,
// because ctest runs the test cases of one binary as parallel processes.
#include <string>

namespace boomrt::test {

// A path under the test's temporary directory that no other call or process uses.
std::string unique_temp(const std::string& name);

// Writes text to a unique temporary file named after name; returns its path.
std::string write_temp(const std::string& name, const std::string& text);

// The whole file (bytes as they are); empty when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace boomrt::test
