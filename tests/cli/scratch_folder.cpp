#include "scratch_folder.h"

#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace partfeed::test {

Scratch_folder::Scratch_folder() {
  char name[] = "/tmp/partfeed_cli_test_XXXXXX";
  if (!mkdtemp(name)) throw std::runtime_error("cannot create a scratch folder");
  path_ = name;
}

Scratch_folder::~Scratch_folder() {
  std::error_code ignored;
  fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ignored);
  fs::remove_all(path_, ignored);
}

std::vector<std::string> Scratch_folder::entries() const {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(path_)) names.push_back(entry.path().filename().string());
  return names;
}

}  // namespace partfeed::test
