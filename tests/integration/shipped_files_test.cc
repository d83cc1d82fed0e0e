// Every file a user is pointed to under experiments/ works as shipped, through the real `haptex`
// executable: each experiment validates (the loader, the object file and its mesh, the plugins and
// their params), and each sweep (a file with `axes:`) plans with no invalid point. A renamed object
// file, a plugin parameter that was removed or a sweep axis that no longer exists fails here by
// name, before a user finds it.
#include "support/csv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace haptex::test {
namespace {

const std::string kHaptex = std::string(HAPTEX_BINARY_DIR) + "/bin/haptex";
const std::string kSource = HAPTEX_SOURCE_DIR;

std::vector<std::string> shipped_yaml_files() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kSource + "/experiments"))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

bool is_sweep(const std::string& path) {
  const std::string text = read_file(path);
  return text.rfind("axes:", 0) == 0 || text.find("\naxes:") != std::string::npos;
}

// `haptex plugins` lists every shipped plugin with what each parameter accepts: a range and its
// unit for numbers, "text" for strings (not a range of ±inf), "true or false" for switches.
TEST(ShippedFiles, PluginsListsEveryPluginWithWhatItsParametersAccept) {
  const CommandResult r = run_command(kHaptex + " plugins");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"haptex.controller.explore_impedance", "haptex.sensor.tactile_array",
                           "haptex.sensor.fingertip_force", "haptex.sensor.dynamic", "haptex.estimator.profile_fit",
                           "haptex.planner.heuristic"})
    EXPECT_NE(r.output.find(name), std::string::npos) << name << "\n" << r.output;
  EXPECT_EQ(r.output.find("[-inf, inf]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("default \"both\"     text"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("default 0.005      range [1e-05, 10] s  high-pass time constant"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("default false      true or false"), std::string::npos) << r.output;
}

TEST(ShippedFiles, EveryExperimentValidatesAndEverySweepPlans) {
  const std::vector<std::string> files = shipped_yaml_files();
  ASSERT_GE(files.size(), 20u) << "experiments/ should hold the paper's, the meshes' and the sweeps' files";
  int experiments = 0, sweeps = 0;
  const std::filesystem::path plans =
      std::filesystem::temp_directory_path() / ("haptex_shipped_" + std::to_string(::getpid()));
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    if (is_sweep(f)) {
      ++sweeps;
      const std::string out = (plans / std::to_string(sweeps)).string();
      const CommandResult r = run_command(kHaptex + " sweep plan " + f + " --out " + out);
      EXPECT_EQ(r.exit_code, 0) << r.output;
      EXPECT_NE(r.output.find(" 0 invalid"), std::string::npos) << r.output;
    } else {
      ++experiments;
      const CommandResult r = run_command(kHaptex + " validate " + f);
      EXPECT_EQ(r.exit_code, 0) << r.output;
    }
  }
  std::filesystem::remove_all(plans);
  EXPECT_GE(experiments, 15);
  EXPECT_GE(sweeps, 3);
}

}  // namespace
}  // namespace haptex::test
