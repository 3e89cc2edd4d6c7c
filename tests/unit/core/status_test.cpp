// SPDX-License-Identifier: Apache-2.0
// Error values name where the damage is; describe() must carry every part that was set.
#include <gtest/gtest.h>

#include "radiance/status.hpp"

namespace radiance {
namespace {

Status inner_failure() {
    return Status::failure(ErrorKind::BadScanline, "RLE overrun").at_offset(1234).in_scanline(7);
}

Status outer() {
    RADIANCE_TRY(inner_failure());
    return Status();
}

TEST(Status, DefaultIsSuccess) {
    Status s;
    EXPECT_TRUE(s.ok());
    EXPECT_TRUE(static_cast<bool>(s));
    EXPECT_EQ(s.describe(), "ok");
}

TEST(Status, DescribeNamesSourceOffsetAndScanline) {
    Status s = inner_failure();
    s.in_source("pic.hdr");
    ASSERT_FALSE(s.ok());
    const std::string text = s.describe();
    EXPECT_NE(text.find("pic.hdr"), std::string::npos) << text;
    EXPECT_NE(text.find("1234"), std::string::npos) << text;
    EXPECT_NE(text.find('7'), std::string::npos) << text;
    EXPECT_NE(text.find("RLE overrun"), std::string::npos) << text;
}

TEST(Status, InnerLocationIsKeptWhenOuterLayersAddTheirs) {
    Status s = inner_failure();
    s.at_offset(99).in_scanline(3).in_source("a.hdr").in_source("b.hdr");
    EXPECT_EQ(s.error().offset, 1234);
    EXPECT_EQ(s.error().scanline, 7);
    EXPECT_EQ(s.error().source, "a.hdr");
}

TEST(Status, LocationSettersDoNothingOnSuccess) {
    Status s;
    s.at_offset(5).in_scanline(5).in_source("x");
    EXPECT_TRUE(s.ok());
    EXPECT_EQ(s.error().offset, -1);
    EXPECT_TRUE(s.error().source.empty());
}

TEST(Status, TryPropagatesTheFailure) {
    Status s = outer();
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::BadScanline);
    EXPECT_EQ(s.error().offset, 1234);
}

TEST(Status, DescribeLeavesOutAbsentParts) {
    Status s = Status::failure(ErrorKind::Io, "disk full");
    EXPECT_EQ(s.describe().find("byte"), std::string::npos) << s.describe();
    EXPECT_EQ(s.describe().find("scanline"), std::string::npos) << s.describe();
    EXPECT_NE(s.describe().find("disk full"), std::string::npos);
}

TEST(Status, EveryKindHasAName) {
    for (ErrorKind k :
         {ErrorKind::Io, ErrorKind::Truncated, ErrorKind::BadHeader, ErrorKind::BadResolution,
          ErrorKind::BadFormat, ErrorKind::BadScanline, ErrorKind::TooLarge, ErrorKind::BadOctree,
          ErrorKind::BadScene, ErrorKind::Unsupported, ErrorKind::InvalidArgument}) {
        ASSERT_NE(error_kind_name(k), nullptr);
        EXPECT_STRNE(error_kind_name(k), "");
    }
}

}  // namespace
}  // namespace radiance
