#pragma once
// SHA-256 (FIPS 180-4), the name of every file in the catalog's
// content-addressed store: equal bytes get equal names, so an image added
// twice is stored once.

#include <string>
#include <string_view>

namespace toile::catalog {

/// The SHA-256 digest of `bytes` as 64 lower-case hexadecimal digits.
std::string sha256_hex(std::string_view bytes);

}  // namespace toile::catalog
