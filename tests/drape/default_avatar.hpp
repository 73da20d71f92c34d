#pragma once
// The built-in avatar of the default size with its landmarks, built once
// for all the drape tests of a binary.

#include "toile/avatar/avatar.hpp"
#include "toile/drape/body.hpp"

namespace toile::test {

inline const DrapeBody& default_avatar() {
  static const DrapeBody body = avatar_body(kDefaultAvatarSize);
  return body;
}

}  // namespace toile::test
