#include "telenano/core/error.hpp"

#include <string>

#include <gtest/gtest.h>

namespace telenano {
namespace {

TEST(Error, InvalidParameterNamesParameterValueAndRule) {
  const InvalidParameter e("--radius", -3e-8, "must be > 0");
  EXPECT_EQ(e.parameter(), "--radius");
  EXPECT_EQ(std::string(e.what()), "--radius = -3e-08: must be > 0");  // shortest round-trip form
  const InvalidParameter s("--branch", "sideways", "must be 'retract' or 'approach'");
  EXPECT_EQ(std::string(s.what()), "--branch = 'sideways': must be 'retract' or 'approach'");
}

TEST(Error, ARenamedParameterKeepsItsValueAndRule) {
  const InvalidParameter e("tip_height", -3e-6, "must be > 0");
  const InvalidParameter r = e.renamed("--tip-height");
  EXPECT_EQ(r.parameter(), "--tip-height");
  EXPECT_EQ(std::string(r.what()), "--tip-height = -3e-06: must be > 0");
  EXPECT_EQ(std::string(r.renamed("h").what()), "h = -3e-06: must be > 0");
}

TEST(Error, FileAndFormatErrorsNameTheFile) {
  const FileError f("/data/scan.gwy", "No such file or directory");
  EXPECT_EQ(f.path(), "/data/scan.gwy");
  EXPECT_EQ(std::string(f.what()), "/data/scan.gwy: No such file or directory");
  const FormatError g("/data/x.002", "nanoscope", "data cut off");
  EXPECT_EQ(g.path(), "/data/x.002");
  EXPECT_EQ(std::string(g.what()), "/data/x.002: nanoscope: data cut off");
}

TEST(Error, OneFamilyCaughtAsError) {
  // The CLI maps every telenano::Error to exit code 2: all three must be one.
  auto caught = [](auto&& thrower) {
    try {
      thrower();
    } catch (const Error&) {
      return true;
    } catch (...) {
    }
    return false;
  };
  EXPECT_TRUE(caught([] { throw InvalidParameter("p", 1.0, "r"); }));
  EXPECT_TRUE(caught([] { throw FileError("f", "r"); }));
  EXPECT_TRUE(caught([] { throw FormatError("f", "fmt", "r"); }));
}

}  // namespace
}  // namespace telenano
