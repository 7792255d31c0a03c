// `ttlsim validate FILE`: check a results file against the machine-readable schema
// (results-schema/v1.json): every dataset present with its shape, dtype and units.
#include <iostream>

#include "app/commands.hpp"
#include "campaign/synthetic_pipeline.hpp"
#include "campaign/tools.hpp"
#include "core/error.hpp"
#include "io/hdf5_file.hpp"

namespace ttlsim::app {

void register_validate(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check a campaign results file against results-schema/");
  static std::string file;
  cmd->add_option("FILE", file, "Results file (HDF5)")->required();
  cmd->callback([] {
    const auto problems = campaign::validate_results(file);
    if (problems.empty()) {
      std::cout << file << ": valid (ttlsim-campaign-results schema v1)\n";
      if (campaign::is_test_double(io::File::open(file, io::Mode::read).attr_string("/", "pipeline")))
        std::cout << file << ": " << campaign::test_double_warning << "\n";
      return;
    }
    for (const auto& p : problems) std::cerr << p << "\n";
    throw InputError(file + ": " + std::to_string(problems.size()) +
                     " schema problem(s); the first: " + problems.front());
  });
}

}  // namespace ttlsim::app
