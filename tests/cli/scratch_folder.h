#pragma once
// A fresh folder under /tmp for files a command-line tool writes, removed
// with everything in it when the test ends.

#include <string>
#include <vector>

namespace partfeed::test {

class Scratch_folder {
 public:
  // Throws std::runtime_error when no folder can be made.
  Scratch_folder();
  // Also when a test took away the owner's permissions.
  ~Scratch_folder();
  Scratch_folder(const Scratch_folder&) = delete;
  Scratch_folder& operator=(const Scratch_folder&) = delete;

  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }
  // File names in the folder, in no particular order.
  std::vector<std::string> entries() const;

 private:
  std::string path_;
};

}  // namespace partfeed::test
