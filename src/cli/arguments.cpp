#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace toile::cli {

void refuse_empty_arguments(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i].empty()) {
      throw UsageError("argument " + std::to_string(i + 1) +
                       " is empty (a file name or value was expected)");
    }
  }
}

}  // namespace toile::cli
