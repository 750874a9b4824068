// Every link in the project's docs and code comments points to a file that exists: markdown links
// `[text](target)` (relative to the .md file), paths written from the repository root
// (`docs/design.md`, `include/orchard_nav/ros/qos.hpp`, `params/planner.yaml`, …; a stem such
// as `src/components/message_conversions` names its .hpp/.cpp) and bare upper-case `README.md`
// style names (found at the root, beside the file or in docs/). Patterns (`docker/fastdds_*.xml`,
// `params/<node>.yaml`) are not links. The checker's own examples (test/project/) are skipped. A
// README once pointed to a DESIGN.md that was never in the repository; this test is what keeps that
// from happening again.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

/// A link found in a text: what it says and what it must resolve to.
struct Link {
  std::string target;  ///< as written
  fs::path resolved;   ///< the file or directory that must exist
  int line = 0;        ///< 1-based line of the link
};

/// Top-level folders whose paths, written from the root, are checked.
const std::vector<std::string> kRootFolders = {"docs",    "include", "src",   "params",
                                               "scripts", "test",    "cmake", "docker",
                                               "idl",     "bench",   "web",   ".ci"};

/// Whether a path exists, or names the files of that stem (`a/b` for `a/b.hpp`, `a/b.cpp`).
bool resolves(const fs::path& p) {
  if (fs::exists(p)) return true;
  if (!fs::is_directory(p.parent_path())) return false;
  const std::string stem = p.filename().string() + ".";
  for (const auto& entry : fs::directory_iterator(p.parent_path())) {
    if (entry.path().filename().string().rfind(stem, 0) == 0) return true;
  }
  return false;
}

bool isPathChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.' ||
         c == '/' || c == '+';
}

int lineOf(const std::string& text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

/// Markdown links of `text` (an .md file in `dir`), outside fenced code blocks; web links,
/// anchors and mail addresses are not files and are left out.
std::vector<Link> markdownLinks(const std::string& text, const fs::path& dir) {
  std::vector<Link> links;
  std::string prose;  // the text with fenced blocks blanked, offsets kept
  bool fenced = false;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("```", 0) == 0) fenced = !fenced;
    prose += (fenced || line.rfind("```", 0) == 0) ? std::string(line.size(), ' ') : line;
    prose += '\n';
  }
  static const std::regex link(R"(\]\(([^)\s]+)\))");
  for (auto it = std::sregex_iterator(prose.begin(), prose.end(), link);
       it != std::sregex_iterator(); ++it) {
    std::string target = (*it)[1].str();
    if (target.find("://") != std::string::npos || target.rfind('#', 0) == 0 ||
        target.rfind("mailto:", 0) == 0) {
      continue;
    }
    target = target.substr(0, target.find('#'));
    links.push_back(
        {target, dir / target, lineOf(prose, static_cast<std::size_t>(it->position()))});
  }
  return links;
}

/// Paths written from the repository root (`docs/design.md`, `src/planner/`), and bare
/// upper-case `NAME.md` names, in any text. A path that continues another one
/// (`build/src/apps/x`, a URL) is not from the root and is skipped, and so is a pattern (the
/// match followed by `*`, `<`, `{` or a regex escape).
std::vector<Link> rootPaths(const std::string& text, const fs::path& root, const fs::path& dir) {
  static const std::regex path = [] {
    std::string folders;
    for (const auto& f : kRootFolders) {
      folders += (folders.empty() ? "" : "|") + (f[0] == '.' ? "\\" + f : f);
    }
    return std::regex("(?:" + folders + R"()/[A-Za-z0-9_./+-]*[A-Za-z0-9_])");
  }();
  static const std::regex bare_md(R"([A-Z][A-Z0-9_-]*\.md\b)");
  std::vector<Link> links;
  for (const auto* pattern : {&path, &bare_md}) {
    for (auto it = std::sregex_iterator(text.begin(), text.end(), *pattern);
         it != std::sregex_iterator(); ++it) {
      const auto at = static_cast<std::size_t>(it->position());
      const auto after = at + static_cast<std::size_t>(it->length());
      if (at > 0 && (isPathChar(text[at - 1]) || text[at - 1] == '$' || text[at - 1] == '{')) {
        continue;
      }
      if (after < text.size() && std::string("*<{\\").find(text[after]) != std::string::npos) {
        continue;
      }
      const std::string target = it->str();
      const int line = lineOf(text, at);
      if (pattern == &path) {
        links.push_back({target, root / target, line});
      } else if (!fs::exists(dir / target) && !fs::exists(root / "docs" / target)) {
        links.push_back({target, root / target, line});
      }
    }
  }
  return links;
}

bool checkedFile(const fs::path& p) {
  static const std::set<std::string> extensions = {".md",   ".hpp", ".cpp",   ".h",   ".c",
                                                   ".yaml", ".sh",  ".cmake", ".xml", ".mjs"};
  const std::string name = p.filename().string();
  return extensions.count(p.extension().string()) != 0 || name == "CMakeLists.txt" ||
         name == "Dockerfile" || name == "run";
}

/// The project's own files: hidden folders, node_modules, output folders and build trees
/// (a folder holding CMakeCache.txt) are skipped.
std::vector<fs::path> projectFiles(const fs::path& root) {
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::path& p = it->path();
    const std::string name = p.filename().string();
    if (it->is_directory()) {
      const bool hidden = name.size() > 1 && name[0] == '.' && name != ".ci";
      if (hidden || name == "node_modules" || name == "out" || fs::exists(p / "CMakeCache.txt")) {
        it.disable_recursion_pending();
      }
      continue;
    }
    if (it->is_regular_file() && checkedFile(p)) files.push_back(p);
  }
  return files;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const fs::path kRoot = ORCHARD_NAV_SOURCE_DIR;

TEST(DocLinkChecker, FindsABrokenMarkdownLinkAndAcceptsAGoodOne) {
  const auto links = markdownLinks(
      "See [the design](design.md#layers), [gone](nothing_here.md), [web](https://x.org/a.md)\n"
      "```\n[in a code block](not_checked.md)\n```\n",
      kRoot / "docs");
  ASSERT_EQ(links.size(), 2u);
  EXPECT_EQ(links[0].target, "design.md");
  EXPECT_TRUE(fs::exists(links[0].resolved));
  EXPECT_EQ(links[1].target, "nothing_here.md");
  EXPECT_FALSE(fs::exists(links[1].resolved));
  EXPECT_EQ(links[1].line, 1);
}

TEST(DocLinkChecker, FindsRootPathsAndBareMarkdownNames) {
  const std::string text =
      "// (docs/design.md section 2), see src/planner/ and params/<node>.yaml;\n"
      "// built in ${BUILD_DIR:-build}/src/apps/orchard_nav, https://github.com/a/b/src/x.cpp\n"
      "// the contract is in DESIGN.md; docker/fastdds_*.xml; src/ros/qos_nothing.hpp\n"
      "// src/components/message_conversions is a stem.\n";
  const auto links = rootPaths(text, kRoot, kRoot / "include");
  std::vector<std::string> targets;
  for (const auto& l : links) targets.push_back(l.target);
  // params/ stops at the placeholder, docker/fastdds_ is a pattern; the build path and the URL
  // continue other paths.
  EXPECT_EQ(targets,
            (std::vector<std::string>{"docs/design.md", "src/planner", "src/ros/qos_nothing.hpp",
                                      "src/components/message_conversions", "DESIGN.md"}));
  ASSERT_EQ(links.size(), 5u);
  EXPECT_TRUE(resolves(links[0].resolved));
  EXPECT_TRUE(resolves(links[1].resolved));
  EXPECT_FALSE(resolves(links[2].resolved));
  EXPECT_TRUE(resolves(links[3].resolved));   // message_conversions.hpp / .cpp
  EXPECT_FALSE(resolves(links[4].resolved));  // no DESIGN.md at the root
  EXPECT_EQ(links[2].line, 3);
  EXPECT_EQ(links[4].line, 3);
}

TEST(DocLinks, EveryLinkInTheProjectResolves) {
  const auto files = projectFiles(kRoot);
  ASSERT_GT(files.size(), 100u) << "source tree not found at " << kRoot;
  std::set<std::string> broken;  // one line per file, line and target
  for (const auto& file : files) {
    if (fs::relative(file, kRoot).string().rfind("test/project/", 0) == 0) continue;
    const std::string text = readFile(file);
    std::vector<Link> links = rootPaths(text, kRoot, file.parent_path());
    if (file.extension() == ".md") {
      const auto md = markdownLinks(text, file.parent_path());
      links.insert(links.end(), md.begin(), md.end());
    }
    for (const auto& link : links) {
      if (!resolves(link.resolved)) {
        broken.insert(fs::relative(file, kRoot).string() + ":" + std::to_string(link.line) + ": " +
                      link.target);
      }
    }
  }
  std::string list;
  for (const auto& b : broken) list += "\n  " + b;
  EXPECT_TRUE(broken.empty()) << broken.size() << " links to files that do not exist:" << list;
}

}  // namespace
