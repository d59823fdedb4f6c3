// Replays a fuzzer's seed corpus as an ordinary test (issue 12): every input of
// tests/corpus/<fuzzer>/ goes through the fuzzer's own LLVMFuzzerTestOneInput, in the release and
// sanitizer builds of the default run, so a regression one of them once caught fails `ctest`
// without the clang fuzz build. The fuzzer's checks abort() on a violation, which fails the test
// and names the input (printed before each one runs).
//   usage: <fuzzer>_corpus_replay CORPUS_DIR
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
        return 2;
    }
    std::vector<std::filesystem::path> inputs;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(argv[1], ec))
        if (entry.is_regular_file()) inputs.push_back(entry.path());
    if (ec || inputs.empty()) {
        std::fprintf(stderr, "%s: no corpus in %s\n", argv[0], argv[1]);
        return 1; // an empty or missing corpus replays nothing: that is a failure, not a pass
    }
    std::sort(inputs.begin(), inputs.end());
    for (const auto& input : inputs) {
        std::ifstream in(input, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                      std::istreambuf_iterator<char>());
        std::fprintf(stderr, "replaying %s (%zu bytes)\n", input.filename().c_str(), bytes.size());
        std::fflush(stderr);
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    }
    std::printf("%zu inputs replayed, no findings\n", inputs.size());
    return 0;
}
