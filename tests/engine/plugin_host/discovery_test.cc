// Plugin discovery against the real test libraries in tests/plugins/: what is found, and the
// exact problem each deliberately broken library produces.
#include "core/build_info.h"
#include "plugin_host/plugin_host.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>

namespace haptex {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::Pair;

const std::string kDir = HAPTEX_TEST_PLUGIN_DIR;
std::string lib(const std::string& file) { return kDir + "/" + file; }

PluginSearchPath test_path() {
  PluginSearchPath path;
  path.directories = {kDir};
  return path;
}

const PluginRegistry& test_registry() {
  static const PluginRegistry registry = PluginRegistry::discover(test_path());
  return registry;
}

std::map<std::string, std::string> problems_by_library(const PluginRegistry& registry) {
  std::map<std::string, std::string> out;
  for (const PluginLoadProblem& p : registry.problems()) out[p.library_path] = p.reason;
  return out;
}

// A scratch folder removed at the end of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag)
      : path_(fs::temp_directory_path() /
              ("haptex_plugin_host_" + tag + "_" + std::to_string(getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string str() const { return path_.string(); }
  std::string operator/(const std::string& file) const { return (path_ / file).string(); }

 private:
  fs::path path_;
};

// Restores an environment variable on scope exit.
class EnvGuard {
 public:
  explicit EnvGuard(const char* name) : name_(name) {
    if (const char* v = std::getenv(name)) old_ = v;
  }
  ~EnvGuard() {
    if (old_)
      setenv(name_, old_->c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(PluginDiscovery, FindsTheGoodController) {
  const DiscoveredPlugin* p = test_registry().find("haptex.test.good_controller");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->library_path, lib("haptex_test_good_controller.so"));
  EXPECT_EQ(p->descriptor->kind, HAPTEX_KIND_CONTROLLER);
  EXPECT_STREQ(p->descriptor->version, "1.2.3");
  ASSERT_EQ(p->descriptor->num_params, 5u);
  EXPECT_STREQ(p->descriptor->params[0].name, "stiffness_Nm_rad");
  EXPECT_STREQ(p->descriptor->params[4].name, "finger");
}

TEST(PluginDiscovery, UsablePluginsInDiscoveryOrder) {
  std::vector<std::string> names;
  for (const DiscoveredPlugin& p : test_registry().plugins()) names.push_back(p.descriptor->name);
  // files in name order; broken libraries and the duplicated name are left out
  EXPECT_THAT(names, ElementsAre("haptex.test.create_fails", "haptex.test.good_controller",
                                 "haptex.test.planner", "haptex.test.repeated",
                                 "haptex.test.step_throws"));
}

TEST(PluginDiscovery, EachBrokenLibraryGivesItsExactProblem) {
  const std::string dup = "duplicate plugin name 'haptex.test.duplicate' in " +
                          lib("haptex_test_duplicate_a.so") + " and " +
                          lib("haptex_test_duplicate_b.so");
  EXPECT_THAT(
      problems_by_library(test_registry()),
      ElementsAre(
          Pair(lib("haptex_test_bad_param.so"),
               "plugin 'haptex.test.bad_param': parameter 'gain' default 12 is outside its range "
               "[0, 10]"),
          Pair(lib("haptex_test_duplicate_a.so"), dup),
          Pair(lib("haptex_test_duplicate_b.so"), dup),
          Pair(lib("haptex_test_missing_entry.so"),
               "no entry point 'haptex_plugin_entry': " + lib("haptex_test_missing_entry.so") +
                   ": undefined symbol: haptex_plugin_entry"),
          Pair(lib("haptex_test_wrong_abi.so"),
               "ABI mismatch (plugin abi=999 scalar=8, host abi=" + std::to_string(HAPTEX_PLUGIN_ABI_VERSION) + " scalar=8)"),
          Pair(lib("haptex_test_wrong_scalar.so"),
               "ABI mismatch (plugin abi=" + std::to_string(HAPTEX_PLUGIN_ABI_VERSION) + " scalar=4, host abi=" + std::to_string(HAPTEX_PLUGIN_ABI_VERSION) + " scalar=8)")));
  EXPECT_EQ(test_registry().problems().size(), 6u);  // one per library, none twice
}

TEST(PluginDiscovery, DuplicatedNameIsNotUsable) {
  EXPECT_EQ(test_registry().find("haptex.test.duplicate"), nullptr);
}

TEST(PluginDiscovery, SameDescriptorListedTwiceIsRegisteredOnce) {
  int count = 0;
  for (const DiscoveredPlugin& p : test_registry().plugins())
    if (std::string(p.descriptor->name) == "haptex.test.repeated") ++count;
  EXPECT_EQ(count, 1);
  EXPECT_EQ(problems_by_library(test_registry()).count(lib("haptex_test_repeated.so")), 0u);
}

TEST(PluginDiscovery, TestPluginsAreNotInTheNormalPluginFolder) {
  EXPECT_NE(std::string(HAPTEX_PLUGIN_DIR), kDir);
  PluginSearchPath path;
  path.directories = {HAPTEX_PLUGIN_DIR};
  path.may_be_missing = {HAPTEX_PLUGIN_DIR};
  const PluginRegistry registry = PluginRegistry::discover(path);
  for (const DiscoveredPlugin& p : registry.plugins())
    EXPECT_NE(std::string(p.descriptor->name).rfind("haptex.test.", 0), 0u) << p.library_path;
  EXPECT_THAT(registry.problems(), IsEmpty());
}

TEST(PluginDiscovery, MissingFolderIsAProblemUnlessMarkedOptional) {
  const std::string missing = "/nonexistent/haptex/plugins";
  PluginSearchPath path;
  path.directories = {missing};
  const PluginRegistry required = PluginRegistry::discover(path);
  ASSERT_EQ(required.problems().size(), 1u);
  EXPECT_EQ(required.problems()[0].library_path, missing);
  EXPECT_EQ(required.problems()[0].reason, "plugin folder does not exist");

  path.may_be_missing = {missing};
  EXPECT_THAT(PluginRegistry::discover(path).problems(), IsEmpty());
}

TEST(PluginDiscovery, AFileOnThePathIsAProblem) {
  ScratchDir scratch("file_on_path");
  std::ofstream(scratch / "not_a_folder") << "x";
  PluginSearchPath path;
  path.directories = {scratch / "not_a_folder"};
  const PluginRegistry registry = PluginRegistry::discover(path);
  ASSERT_EQ(registry.problems().size(), 1u);
  EXPECT_EQ(registry.problems()[0].reason, "is on the plugin search path but is not a folder");
}

TEST(PluginSearchPathTest, StandardIsBuildFolderThenEnvironment) {
  EnvGuard guard("HAPTEX_PLUGIN_PATH");
  setenv("HAPTEX_PLUGIN_PATH", "/tmp/haptex_a::/tmp/haptex_b:", 1);
  const PluginSearchPath path = PluginSearchPath::standard();
  EXPECT_THAT(path.directories, ElementsAre(build_plugin_dir(), "/tmp/haptex_a", "/tmp/haptex_b"));
  EXPECT_THAT(path.may_be_missing, ElementsAre(build_plugin_dir()));
  EXPECT_EQ(path.str(), std::string(build_plugin_dir()) + ":/tmp/haptex_a:/tmp/haptex_b");

  // folders from HAPTEX_PLUGIN_PATH must exist; the build folder need not
  const PluginRegistry registry = PluginRegistry::discover(path);
  std::vector<std::string> missing;
  for (const PluginLoadProblem& p : registry.problems())
    if (p.reason == "plugin folder does not exist") missing.push_back(p.library_path);
  EXPECT_THAT(missing, ElementsAre("/tmp/haptex_a", "/tmp/haptex_b"));

  unsetenv("HAPTEX_PLUGIN_PATH");
  EXPECT_THAT(PluginSearchPath::standard().directories, ElementsAre(build_plugin_dir()));
}

TEST(PluginDiscovery, OnlyRegularSoFilesAreOpenedInNameOrder) {
  ScratchDir scratch("filter");
  fs::copy_file(lib("haptex_test_missing_entry.so"), scratch / "b_missing.so");
  fs::copy_file(lib("haptex_test_wrong_abi.so"), scratch / "a_wrong_abi.so");
  fs::copy_file(lib("haptex_test_good_controller.so"), scratch / "c_good.so");
  fs::copy_file(lib("haptex_test_wrong_scalar.so"), scratch / "d_wrong_scalar.so.1");  // not *.so
  fs::create_directories(scratch / "e_folder.so");                                    // not a file
  std::ofstream(scratch / "notes.txt") << "not a plugin";
  PluginSearchPath path;
  path.directories = {scratch.str()};
  const PluginRegistry registry = PluginRegistry::discover(path);
  ASSERT_EQ(registry.problems().size(), 2u);
  EXPECT_EQ(registry.problems()[0].library_path, scratch / "a_wrong_abi.so");
  EXPECT_EQ(registry.problems()[1].library_path, scratch / "b_missing.so");
  ASSERT_EQ(registry.plugins().size(), 1u);
  EXPECT_EQ(registry.plugins()[0].library_path, scratch / "c_good.so");
}

TEST(PluginDiscovery, AFileThatIsNotALibraryGivesTheDlopenError) {
  ScratchDir scratch("not_elf");
  std::ofstream(scratch / "text.so") << "this is not an ELF file\n";
  PluginSearchPath path;
  path.directories = {scratch.str()};
  const PluginRegistry registry = PluginRegistry::discover(path);
  ASSERT_EQ(registry.problems().size(), 1u);
  EXPECT_EQ(registry.problems()[0].library_path, scratch / "text.so");
  // the dlerror() text, which names the file
  EXPECT_THAT(registry.problems()[0].reason,
              ::testing::StartsWith("cannot be loaded: " + (scratch / "text.so") + ": "));
}

TEST(PluginDiscovery, TwoCopiesOfOneLibraryAreDuplicates) {
  ScratchDir scratch("copies");
  fs::copy_file(lib("haptex_test_good_controller.so"), scratch / "one.so");
  fs::copy_file(lib("haptex_test_good_controller.so"), scratch / "two.so");
  PluginSearchPath path;
  path.directories = {scratch.str()};
  const PluginRegistry registry = PluginRegistry::discover(path);
  EXPECT_THAT(registry.plugins(), IsEmpty());
  ASSERT_EQ(registry.problems().size(), 2u);
  EXPECT_EQ(registry.problems()[0].reason,
            "duplicate plugin name 'haptex.test.good_controller' in " + (scratch / "one.so") +
                " and " + (scratch / "two.so"));
}

TEST(PluginDiscovery, OneFileReachedTwiceIsNotADuplicate) {
  // the same folder listed twice, and a symlink to a library already loaded
  ScratchDir scratch("symlink");
  fs::create_symlink(lib("haptex_test_good_controller.so"), scratch / "link_to_good.so");
  PluginSearchPath path;
  path.directories = {kDir, kDir + "/", scratch.str()};
  const PluginRegistry registry = PluginRegistry::discover(path);
  EXPECT_EQ(registry.problems().size(), test_registry().problems().size());
  EXPECT_EQ(registry.plugins().size(), test_registry().plugins().size());
  ASSERT_NE(registry.find("haptex.test.good_controller"), nullptr);
  EXPECT_EQ(registry.find("haptex.test.good_controller")->library_path,
            lib("haptex_test_good_controller.so"));
}

TEST(PluginDiscovery, RegistryStaysUsableAfterAMove) {
  PluginRegistry first = PluginRegistry::discover(test_path());
  const DiscoveredPlugin* before = first.find("haptex.test.good_controller");
  PluginRegistry second = std::move(first);
  const DiscoveredPlugin* after = second.find("haptex.test.good_controller");
  ASSERT_NE(after, nullptr);
  EXPECT_EQ(before, after);  // references handed out before the move stay valid
  EXPECT_STREQ(after->descriptor->name, "haptex.test.good_controller");
}

TEST(PluginKindName, NamesEveryKind) {
  EXPECT_STREQ(plugin_kind_name(HAPTEX_KIND_CONTROLLER), "controller");
  EXPECT_STREQ(plugin_kind_name(HAPTEX_KIND_PLANNER), "planner");
  EXPECT_STREQ(plugin_kind_name(HAPTEX_KIND_SENSOR), "sensor");
  EXPECT_STREQ(plugin_kind_name(HAPTEX_KIND_ESTIMATOR), "estimator");
  EXPECT_STREQ(plugin_kind_name(0), "unknown");
  EXPECT_STREQ(plugin_kind_name(99), "unknown");
}

TEST(PluginName, DottedNamesOnly) {
  EXPECT_TRUE(is_plugin_name("haptex.controller.hold_impedance"));
  EXPECT_TRUE(is_plugin_name("lab.v2"));
  EXPECT_FALSE(is_plugin_name("hold_impedance"));
  EXPECT_FALSE(is_plugin_name(""));
  EXPECT_FALSE(is_plugin_name(".a.b"));
  EXPECT_FALSE(is_plugin_name("a..b"));
  EXPECT_FALSE(is_plugin_name("a.b."));
  EXPECT_FALSE(is_plugin_name("Haptex.controller"));
  EXPECT_FALSE(is_plugin_name("x/y.so"));
  EXPECT_FALSE(is_plugin_name("a.b-c"));
  EXPECT_FALSE(is_plugin_name("good_controller.so"));
  EXPECT_TRUE(is_plugin_name("lab.solver"));
}

}  // namespace
}  // namespace haptex
