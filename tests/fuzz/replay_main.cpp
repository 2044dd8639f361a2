// A main() for the fuzz target when it is built without libFuzzer (GCC, or a
// plain ctest run): replays the files given on the command line through
// LLVMFuzzerTestOneInput, so the seed corpus and any crash reproducer run as an
// ordinary test. Exit code 0 when every input ran.
#include <cstdint>
#include <cstdio>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  int ran = 0;
  for (int i = 1; i < argc; ++i) {
    std::FILE* fp = std::fopen(argv[i], "rb");
    if (fp == nullptr) {
      std::fprintf(stderr, "replay: cannot open %s\n", argv[i]);
      return 2;
    }
    std::vector<std::uint8_t> buf;
    std::uint8_t chunk[4096];
    std::size_t n;
    while ((n = std::fread(chunk, 1, sizeof chunk, fp)) > 0) buf.insert(buf.end(), chunk, chunk + n);
    std::fclose(fp);
    LLVMFuzzerTestOneInput(buf.data(), buf.size());
    ++ran;
  }
  std::printf("replay: %d inputs, no crash\n", ran);
  return ran > 0 ? 0 : 2;
}
