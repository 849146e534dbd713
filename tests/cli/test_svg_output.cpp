// fence_design --svg: the drawing is written whole, in place of any old file,
// and a bad path or bad request fails before any design work, leaving nothing.

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.h"
#include "scratch_folder.h"

using partfeed::test::run_command;
using partfeed::test::Scratch_folder;
namespace fs = std::filesystem;

namespace {

std::string part(const char* name) { return std::string(PARTFEED_DATA_DIR) + "/parts/" + name; }

}  // namespace

TEST_CASE("option --svg writes the drawing and leaves no temporary file", "[cli][svg]") {
  Scratch_folder folder;
  const std::string svg = folder.file("seed.svg");
  const auto r = run_command(FENCE_DESIGN_BINARY, {"--svg", svg, part("seed000_example.json")});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Matchers::Contains("fence design"));  // the result is still printed
  const std::string drawing = partfeed::test::read_file(svg);
  CHECK(drawing.rfind("<svg", 0) == 0);
  CHECK(drawing.find("</svg>") != std::string::npos);
  CHECK(folder.entries() == std::vector<std::string>{"seed.svg"});
  struct stat info {};
  REQUIRE(stat(svg.c_str(), &info) == 0);
  CHECK((info.st_mode & S_IRUSR) != 0);
  CHECK((info.st_mode & 0777) != 0600);  // not mkstemp's private mode
}

TEST_CASE("option --svg replaces an existing file, and works with --format json", "[cli][svg]") {
  Scratch_folder folder;
  const std::string svg = folder.file("old.svg");
  std::ofstream(svg) << "old contents";
  const auto r = run_command(FENCE_DESIGN_BINARY, {"--format", "json", "--svg", svg, part("seed000_example.json")});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(partfeed::test::read_file(svg).rfind("<svg", 0) == 0);
  CHECK(folder.entries() == std::vector<std::string>{"old.svg"});
}

TEST_CASE("option --belt-width sets the drawn belt", "[cli][svg]") {
  Scratch_folder folder;
  const std::string svg = folder.file("wide.svg");
  const auto r = run_command(FENCE_DESIGN_BINARY, {"--svg", svg, "--belt-width", "20000", part("seed000_example.json")});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string drawing = partfeed::test::read_file(svg);
  const auto wall = drawing.find("class=\"wall\"");
  REQUIRE(wall != std::string::npos);
  CHECK_THAT(drawing.substr(wall), Catch::Matchers::Contains("x1=\"20000\""));
}

TEST_CASE("a path that cannot be written fails with status 2 before any design, leaving nothing", "[cli][svg]") {
  SECTION("a missing folder") {
    const auto r = run_command(FENCE_DESIGN_BINARY, {"--svg", "/nonexistent/dir/x.svg", part("seed000_example.json")});
    CHECK(r.status == 2);
    CHECK(r.out.empty());  // no design was printed, so none was made
    CHECK_THAT(r.err, Catch::Matchers::Contains("/nonexistent/dir/x.svg"));
    CHECK_FALSE(fs::exists("/nonexistent/dir"));
  }
  SECTION("a folder where the file should be") {
    Scratch_folder folder;
    const auto r = run_command(FENCE_DESIGN_BINARY, {"--svg", folder.path(), part("seed000_example.json")});
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Matchers::Contains("folder"));
    CHECK(folder.entries().empty());
  }
  SECTION("a folder that is not writable") {
    if (geteuid() == 0) return;  // root writes anywhere
    Scratch_folder folder;
    fs::permissions(folder.path(), fs::perms::owner_read | fs::perms::owner_exec);
    const auto r = run_command(FENCE_DESIGN_BINARY, {"--svg", folder.file("x.svg"), part("seed000_example.json")});
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Matchers::Contains("not writable"));
    fs::permissions(folder.path(), fs::perms::owner_all);
    CHECK(folder.entries().empty());
  }
}

TEST_CASE("option --svg refuses what it cannot draw, with status 2 and no file", "[cli][svg]") {
  Scratch_folder folder;
  const std::string svg = folder.file("x.svg");
  SECTION("several parts") {
    const auto r = run_command(FENCE_DESIGN_BINARY, {"--svg", svg, part("square.json"), part("seed000_example.json")});
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Matchers::Contains("--svg takes one part file"));
    CHECK(r.out.empty());
  }
  SECTION("a belt no wider than the part") {
    const auto r = run_command(FENCE_DESIGN_BINARY, {"--svg", svg, "--belt-width", "3000", part("seed000_example.json")});
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Matchers::Contains("--belt-width"));
    CHECK(r.out.empty());
  }
  SECTION("a belt width that is not positive") {
    for (const char* width : {"0", "-5", "nan", "inf"}) {
      const auto r = run_command(FENCE_DESIGN_BINARY, {"--svg", svg, "--belt-width", width, part("seed000_example.json")});
      INFO(width);
      CHECK(r.status == 2);
    }
  }
  SECTION("a belt width without --svg") {
    const auto r = run_command(FENCE_DESIGN_BINARY, {"--belt-width", "20000", part("seed000_example.json")});
    CHECK(r.status == 2);
  }
  SECTION("a push plan") {
    const auto r = run_command(FENCE_DESIGN_BINARY, {"--svg", svg, "--unconstrained", part("seed000_example.json")});
    CHECK(r.status == 2);
  }
  CHECK(folder.entries().empty());
}

TEST_CASE("no design, no drawing", "[cli][svg]") {
  Scratch_folder folder;
  const auto r =
      run_command(FENCE_DESIGN_BINARY, {"--svg", folder.file("x.svg"), "--min-tolerance", "60", part("seed000_example.json")});
  CHECK(r.status == 1);
  CHECK_THAT(r.out, Catch::Matchers::Contains("no design"));
  CHECK(folder.entries().empty());
}

TEST_CASE("a belt too narrow for the design is drawn with a warning on stderr", "[cli][svg]") {
  Scratch_folder folder;
  const auto r =
      run_command(FENCE_DESIGN_BINARY, {"--svg", folder.file("x.svg"), "--belt-width", "5000", part("seed000_example.json")});
  CHECK(r.status == 0);
  CHECK_THAT(r.err, Catch::Matchers::Contains("too narrow"));
  CHECK(folder.entries() == std::vector<std::string>{"x.svg"});
}
