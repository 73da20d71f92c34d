#include "toile/warp/control_mesh.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace toile {
namespace {

TEST(ControlMesh, GridSpansTheRectangle) {
  const ControlMesh m = make_control_mesh(cv::Rect2f(10, 20, 300, 100), 3, 4);
  ASSERT_EQ(m.points.size(), 12u);
  EXPECT_EQ(m.at(0, 0), cv::Point2f(10, 20));
  EXPECT_EQ(m.at(2, 3), cv::Point2f(310, 120));
  EXPECT_EQ(m.at(1, 1), cv::Point2f(110, 70));
  EXPECT_EQ(mesh_bounds(m), cv::Rect2f(10, 20, 300, 100));
  EXPECT_FALSE(find_fold_over(m, true).has_value());
}

TEST(ControlMesh, ReportsTheCellOfAFoldOver) {
  ControlMesh m = make_control_mesh(cv::Rect2f(0, 0, 300, 300), 4, 4);
  m.at(1, 2).x = m.at(1, 1).x - 5;  // crosses its left neighbour along row 1
  auto f = find_fold_over(m, false);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, FoldOver::Kind::kRow);
  EXPECT_EQ(f->row, 1);
  EXPECT_EQ(f->col, 1);
  EXPECT_NE(f->describe().find("row 1, column 1"), std::string::npos);

  m = make_control_mesh(cv::Rect2f(0, 0, 300, 300), 4, 4);
  m.at(3, 0).y = m.at(2, 0).y;  // touches the point above it
  f = find_fold_over(m, false);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, FoldOver::Kind::kColumn);
  EXPECT_EQ(f->row, 2);
  EXPECT_EQ(f->col, 0);
}

TEST(ControlMesh, ConcaveCellsAreRefusedOnlyWhenConvexityIsRequired) {
  ControlMesh m = make_control_mesh(cv::Rect2f(0, 0, 100, 100), 2, 2);
  // Pull the bottom-right corner deep inside: rows and columns stay ordered,
  // the cell becomes a dart (concave at that corner).
  m.at(1, 1) = {30, 30};
  EXPECT_FALSE(find_fold_over(m, false).has_value());
  const auto f = find_fold_over(m, true);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, FoldOver::Kind::kCell);
}

TEST(ControlMesh, NonFiniteAndMalformedMeshesAreInvalid) {
  ControlMesh m = make_control_mesh(cv::Rect2f(0, 0, 100, 100), 3, 3);
  m.at(1, 1).x = std::nanf("");
  EXPECT_TRUE(find_fold_over(m, false).has_value());
  ControlMesh short_mesh{3, 3, {{0, 0}}};
  EXPECT_TRUE(find_fold_over(short_mesh, false).has_value());
}

}  // namespace
}  // namespace toile
