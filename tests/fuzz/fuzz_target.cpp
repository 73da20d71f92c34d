// A libFuzzer target: one reader's fuzz entry (TOILE_FUZZ_ENTRY, set per
// target by tests/fuzz/CMakeLists.txt).

#include <cstddef>
#include <cstdint>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)toile::fuzz::TOILE_FUZZ_ENTRY({data, size});
  return 0;
}
