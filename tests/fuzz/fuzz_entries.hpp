#pragma once
// One entry per reader the project has, as a fuzzer drives it: the bytes go
// in as a file's content (or the command line), a reader may refuse them
// with InputError (or a usage error), and anything else escaping — a crash,
// another exception, a sanitizer report — is a bug. Each returns the
// refusal's message, or nothing when the input was read. The libFuzzer targets
// (tests/fuzz/fuzz_target.cpp) and the regression test that replays the
// inputs found (tests/fuzz/regression_test.cpp) call these.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace toile::fuzz {

using Bytes = std::span<const std::uint8_t>;

std::string mapping_xml(Bytes data);   ///< parse_mapping_document + validate_mapping_document
std::string cloth(Bytes data);         ///< parse_cloth, then the garments it holds
std::string pattern_json(Bytes data);  ///< parse_pattern_json
std::string garmentcode(Bytes data);   ///< import_garmentcode
std::string dxf(Bytes data);           ///< parse_dxf_aama, then writing what it read
std::string mesh(Bytes data);          ///< import_mesh (Assimp), OBJ or glTF by the first byte
std::string image(Bytes data);     ///< sniff_image_size + decode_image, as the catalog reads images
std::string cli_args(Bytes data);  ///< `toile map` / `toile drape` option parsing, NUL-separated

struct Entry {
  std::string_view name;
  std::string (*run)(Bytes);
};

/// Every entry, by the name of its fuzz target (fuzz_NAME) and folder of
/// regression inputs (tests/fuzz/regressions/NAME).
const std::vector<Entry>& entries();

}  // namespace toile::fuzz
