// Opening a file through the MPI-IO driver (H5Pset_fapl_mpio) on one rank, as the campaign does on many.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/hdf5_file.hpp"  // first: it keeps MPI's C++ bindings out of <mpi.h>

using namespace ttlsim::io;

// MPI starts only when this suite runs: test_io also holds the serial io tests, which the
// sanitizer pass runs with leak detection, and Open MPI's own allocations must stay out of them.
class Hdf5Mpio : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    int init = 0;
    MPI_Initialized(&init);
    if (!init) MPI_Init(nullptr, nullptr);
  }
  static void TearDownTestSuite() {
    int fin = 0;
    MPI_Finalized(&fin);
    if (!fin) MPI_Finalize();
  }
};

TEST_F(Hdf5Mpio, ParallelCreateWriteAndSerialReadBack) {
  const auto p =
      std::filesystem::temp_directory_path() / ("ttlsim_io_mpio_" + std::to_string(::getpid()) + ".h5");
  MPI_Comm comm = MPI_COMM_WORLD;
  {
    File f = File::create(p.string(), Mode::truncate, &comm);
    EXPECT_TRUE(f.parallel());
    f.create_dataset("results/rms", Shape{4, 2}, "m/rad");
    const double rows[] = {1.0, 2.0, 3.0, 4.0};
    f.write_rows("results/rms", 1, rows, 2);
    f.set_attr("/", "schema", "1");
  }
  const File f = File::open(p.string());
  EXPECT_FALSE(f.parallel());
  const Array a = f.read("results/rms", {4, 2});
  EXPECT_EQ(a.data, (std::vector<double>{0, 0, 1, 2, 3, 4, 0, 0}));
  EXPECT_EQ(f.units("results/rms"), "m/rad");
  EXPECT_EQ(f.attr_string("/", "schema"), "1");
  std::filesystem::remove(p);
}
