#pragma once
// Runs the boomrt tool of this build (BOOMRT_CLI) as a user would and captures
// what it prints.
#include <string>
#include <vector>

#include "run_process.hpp"
#include "temp_files.hpp"

namespace boomrt::test {

using CliResult = ProcessResult;

// `boomrt ARGS...`
inline CliResult run_cli(const std::vector<std::string>& args) { return run_tool(BOOMRT_CLI, args); }

// `boomrt LINE`, LINE split into words as a POSIX shell splits it when it has only
// blanks and single quotes: tests that read as the command a user types.
inline CliResult run_cli_line(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false, quoted = false;
  for (const char c : line) {
    if (quoted) {
      if (c == '\'') {
        quoted = false;
      } else {
        word += c;
      }
    } else if (c == '\'') {
      quoted = in_word = true;
    } else if (c == ' ') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(word);
  return run_cli(words);
}

}  // namespace boomrt::test
