// Every public header of assembly/ compiles on its own and together.
#include <gtest/gtest.h>

#include "werkbank/assembly/assembly.hpp"
#include "werkbank/assembly/description.hpp"
#include "werkbank/assembly/fusion.hpp"
#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/part.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/assembly/recognition.hpp"
#include "werkbank/assembly/store.hpp"

namespace werkbank::assembly {
namespace {

TEST(AssemblyApi, PartTokenFieldsCompare) {
  Part a{"red", "round-bolt", "1"};
  Part b{"red", "round-bolt", "2"};
  EXPECT_FALSE(a == b);
  EXPECT_TRUE(a < b);
}

}  // namespace
}  // namespace werkbank::assembly
