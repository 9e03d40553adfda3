// Path CSV files: what loads, exactly; what does not, with one message naming file and line.
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "task/path/builtin_paths.h"
#include "task/path/path_io.h"

namespace vpf::task {
namespace {

using testing::HasSubstr;

class PathIoTest : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("vpf_path_io_test_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& content) const {
    const std::string file = (dir_ / name).string();
    std::ofstream(file, std::ios::binary) << content;
    return file;
  }

  // The PathError message of loading `content`, or "" if it loaded.
  std::string load_error(const std::string& name, const std::string& content,
                         const PathLimits& limits = PathLimits{}) const {
    const std::string file = write(name, content);
    try {
      load_path_csv(file, limits);
    } catch (const PathError& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir_;
};

TEST_F(PathIoTest, LoadsAValidFileExactly) {
  const std::string file = write("ok.csv", "x_m,y_m\n0.1,-0.2\n0.11,-0.2\n0.12,-0.19\n");
  const Path path = load_path_csv(file);
  EXPECT_EQ(path.name, file);
  ASSERT_EQ(path.waypoints_m.size(), 3u);
  EXPECT_EQ(path.waypoints_m[0], Eigen::Vector2d(0.1, -0.2));
  EXPECT_EQ(path.waypoints_m[1], Eigen::Vector2d(0.11, -0.2));
  EXPECT_EQ(path.waypoints_m[2], Eigen::Vector2d(0.12, -0.19));
}

TEST_F(PathIoTest, ToleratesBomCrlfWhitespaceCommentsAndBlankLines) {
  const std::string file = write("messy.csv",
                                 "\xEF\xBB\xBF# exported by a spreadsheet\r\n"
                                 "  x_m , y_m \r\n"
                                 "# first point\r\n"
                                 "\t0.1 ,\t-0.2\r\n"
                                 "\r\n"
                                 "+0.11, -2e-1 \r\n"
                                 "\r\n\r\n  \n");
  const Path path = load_path_csv(file);
  ASSERT_EQ(path.waypoints_m.size(), 2u);
  EXPECT_EQ(path.waypoints_m[0], Eigen::Vector2d(0.1, -0.2));
  EXPECT_EQ(path.waypoints_m[1], Eigen::Vector2d(0.11, -0.2));
}

TEST_F(PathIoTest, LoadsTheExampleFilesInTestData) {
  for (const char* name : {"u_turn.csv", "kinked.csv"}) {
    const std::string file = std::string(VPF_SOURCE_DIR) + "/tests/data/paths/" + name;
    const Path path = load_path_csv(file);
    EXPECT_GT(path.waypoints_m.size(), 50u) << name;
  }
}

struct BadFile {
  const char* name;
  const char* content;
  const char* line;     // ":N:" expected in the message
  const char* problem;  // a phrase expected in the message
};

TEST_F(PathIoTest, EachProblemGivesOneMessageWithFileAndLine) {
  const BadFile cases[] = {
      {"empty.csv", "", ":1:", "empty"},
      {"only_comments.csv", "# nothing here\n\n", ":1:", "empty"},
      {"header.csv", "x,y\n0,0\n0.01,0\n", ":1:", "header is 'x,y', expected 'x_m,y_m'"},
      {"no_header.csv", "0,0\n0.01,0\n", ":1:", "expected 'x_m,y_m'"},
      {"three_columns.csv", "x_m,y_m\n0,0\n0.01,0,0\n", ":3:", "expected 2 values"},
      {"one_column.csv", "x_m,y_m\n0,0\n0.01\n", ":3:", "found 1"},
      {"trailing_comma.csv", "x_m,y_m\n0,0,\n", ":2:", "found 3"},
      {"not_a_number.csv", "x_m,y_m\n0,0\n0.01,abc\n", ":3:", "'abc' in column y_m is not a number"},
      {"partly_a_number.csv", "x_m,y_m\n0.01m,0\n", ":2:", "'0.01m' in column x_m is not a number"},
      {"empty_value.csv", "x_m,y_m\n,0\n", ":2:", "empty value in column x_m"},
      {"nan.csv", "x_m,y_m\n0,0\nnan,0\n", ":3:", "not a finite number"},
      {"inf.csv", "x_m,y_m\n0,0\n0,-inf\n", ":3:", "not a finite number"},
      {"huge.csv", "x_m,y_m\n0,0\n1e999,0\n", ":3:", "out of range"},
      {"no_points.csv", "# comment\nx_m,y_m\n", ":2:", "0 waypoint(s), needs at least 2"},
      {"one_point.csv", "x_m,y_m\n0,0\n\n", ":2:", "1 waypoint(s), needs at least 2"},
      {"duplicate.csv", "x_m,y_m\n0,0\n0.01,0\n0.01,0.0005\n", ":4:", "duplicate point"},
      {"gap.csv", "x_m,y_m\n0,0\n0.01,0\n0.1,0\n", ":4:", "further than the maximum spacing 0.05 m"},
      {"outside.csv", "x_m,y_m\n0.49,0\n0.51,0\n",
       ":3:", "waypoint 1 (x_m=0.51, y_m=0) is outside the workbench area x in [-0.5, 0.5]"},
      {"outside_y.csv", "x_m,y_m\n0,-0.41\n0,-0.43\n", ":3:", "y in [-0.42, 0.42] m"},
  };
  for (const BadFile& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string message = load_error(c.name, c.content);
    EXPECT_THAT(message, HasSubstr(c.name));
    EXPECT_THAT(message, HasSubstr(c.line));
    EXPECT_THAT(message, HasSubstr(c.problem));
  }
}

TEST_F(PathIoTest, MissingFileIsNamed) {
  const std::string file = (dir_ / "does_not_exist.csv").string();
  try {
    load_path_csv(file);
    FAIL() << "expected PathError";
  } catch (const PathError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file));
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  }
  EXPECT_THROW(load_path_csv(dir_.string()), PathError);  // a directory is not a file
}

TEST_F(PathIoTest, UnreachablePointsAreReportedWithTheirLine) {
  PathLimits limits;
  // Stand-in for the robot's IK: nothing left of x = 0 is reachable.
  limits.reachable = [](Eigen::Vector2d p) { return p.x() >= 0.0; };
  const std::string message =
      load_error("unreachable.csv", "x_m,y_m\n0.02,0\n0.01,0\n# going left\n-0.005,0\n", limits);
  EXPECT_THAT(message, HasSubstr("unreachable.csv:5: waypoint 2 (x_m=-0.005, y_m=0)"));
  EXPECT_THAT(message, HasSubstr("not reachable"));
}

TEST_F(PathIoTest, LimitsAreConfigurable) {
  PathLimits limits;
  limits.min_waypoints = 3;
  EXPECT_THAT(load_error("two.csv", "x_m,y_m\n0,0\n0.01,0\n", limits), HasSubstr("at least 3"));
  limits = PathLimits{};
  limits.max_spacing_m = 0.2;
  limits.area_min_m = {-2.0, -2.0};
  limits.area_max_m = {2.0, 2.0};
  EXPECT_EQ(load_error("wide.csv", "x_m,y_m\n1.0,-1.9\n1.15,-1.9\n1.3,-1.9\n", limits), "");
}

TEST_F(PathIoTest, SaveThenLoadIsExact) {
  Path path{"random", {}};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> step(0.002, 0.03), angle(-3.14159, 3.14159);
  Eigen::Vector2d p(1.0 / 3.0, -0.0);
  for (int i = 0; i < 200; ++i) {
    path.waypoints_m.push_back(p);
    const double a = angle(rng);
    p += step(rng) * Eigen::Vector2d(std::cos(a), std::sin(a));
    p = p.cwiseMax(Eigen::Vector2d(-0.49, -0.41)).cwiseMin(Eigen::Vector2d(0.49, 0.41));
  }
  path.waypoints_m.push_back({0.1 + 0.2, 1e-300});
  PathLimits limits;
  limits.min_spacing_m = 0.0;  // the clamping above may pile points on the border
  limits.max_spacing_m = 2.0;  // the last point jumps across the bench
  for (const Path& original : {path, builtin_training_path(), builtin_test_path()}) {
    const std::string file = (dir_ / (original.name + ".csv")).string();
    save_path_csv(original, file);
    const Path loaded = load_path_csv(file, limits);
    ASSERT_EQ(loaded.waypoints_m.size(), original.waypoints_m.size());
    for (std::size_t i = 0; i < loaded.waypoints_m.size(); ++i) {
      ASSERT_EQ(loaded.waypoints_m[i], original.waypoints_m[i]) << original.name << " " << i;
    }
  }
}

TEST_F(PathIoTest, SaveToAnUnwritablePlaceFails) {
  const std::string file = (dir_ / "no_such_dir" / "p.csv").string();
  try {
    save_path_csv(builtin_test_path(), file);
    FAIL() << "expected PathError";
  } catch (const PathError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file));
  }
}

TEST_F(PathIoTest, SparseFileCanBeResampledOnLoad) {
  const std::string file = write("sparse.csv", "x_m,y_m\n-0.3,0\n0,0\n0,0.2\n");
  EXPECT_THROW(load_path_csv(file), PathError);  // 0.3 m gaps
  const Path path = load_path_csv(file, PathLimits{}, 0.01);
  EXPECT_EQ(path.waypoints_m.size(), 51u);
  EXPECT_EQ(path.waypoints_m.front(), Eigen::Vector2d(-0.3, 0.0));
  EXPECT_EQ(path.waypoints_m.back(), Eigen::Vector2d(0.0, 0.2));
  // Errors in the file's own points still name their line.
  const std::string outside = write("sparse_outside.csv", "x_m,y_m\n-0.3,0\n0,0\n0,0.6\n");
  try {
    load_path_csv(outside, PathLimits{}, 0.01);
    FAIL() << "expected PathError";
  } catch (const PathError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sparse_outside.csv:4:"));
  }
}

}  // namespace
}  // namespace vpf::task
