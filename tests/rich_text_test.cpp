#include <catch2/catch.hpp>

#include "text/rich_text.h"

using namespace shadestep;

TEST_CASE("concat puts its pieces one after another", "[rich_text]") {
  const std::string name = "Polygon";
  CHECK(concat({name, " ", "3", " has the normal ", std::string_view("N_3", 3), "."}) == "Polygon 3 has the normal N_3.");
  CHECK(concat({}).empty());
  CHECK(concat({"", "a", "", "b"}) == "ab");
  // A piece longer than any small-string buffer, and a piece with a NUL inside it, kept whole.
  const std::string long_piece(100, 'x');
  CHECK(concat({long_piece, "y"}) == std::string(100, 'x') + "y");
  CHECK(concat({std::string_view("a\0b", 3), "c"}) == std::string("a\0bc", 4));
}
