#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "toile/file_io.hpp"

namespace toile::cli {

void refuse_empty_arguments(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i].empty()) {
      throw UsageError("argument " + std::to_string(i + 1) +
                       " is empty (a file name or value was expected)");
    }
  }
}

std::filesystem::path output_path(const std::string& arg) {
  return arg == "-" ? std::filesystem::path(kStandardOutputPath) : std::filesystem::path(arg);
}

bool refuse_two_standard_outputs(std::initializer_list<NamedOutput> outputs) {
  std::string first;
  for (const NamedOutput& o : outputs) {
    if (*o.value != "-") continue;
    if (!first.empty()) {
      throw UsageError(first + " and " + std::string(o.option) +
                       " both go to standard output (-); give one of them a file");
    }
    first = o.option;
  }
  return !first.empty();
}

void refuse_standard_output_folder(std::string_view option, const std::string& value) {
  if (value == "-") {
    throw UsageError(std::string(option) + " names a folder; it cannot be standard output (-)");
  }
}

void refuse_other_extension(std::string_view option, const std::string& value,
                            std::string_view extension, std::string_view writes) {
  if (value.empty() || value == "-") return;
  std::string given = std::filesystem::path(value).extension().string();
  std::transform(given.begin(), given.end(), given.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (given.empty() || given == extension)
    return;  // no extension: a device, a FIFO, the user's choice
  throw UsageError(std::string(option) + " " + value + ": " + std::string(option) + " writes " +
                   std::string(writes) + "; name it *" + std::string(extension));
}

}  // namespace toile::cli
