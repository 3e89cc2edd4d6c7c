// SPDX-License-Identifier: Apache-2.0
// CalendarTime arithmetic: seconds since 1970 against values computed independently (Python's
// calendar.timegm), across leap days, the century rule, the 400-year rule and times before 1970.
#include <gtest/gtest.h>

#include "radiance/info_header.hpp"

namespace radiance {
namespace {

struct Known {
    CalendarTime time;
    int64_t seconds;
};

// calendar.timegm((y, m, d, hh, mm, ss, 0, 0, 0)) for each.
const Known kKnown[] = {
    {{1970, 1, 1, 0, 0, 0}, 0},
    {{1969, 12, 31, 23, 59, 59}, -1},
    {{2000, 3, 1, 0, 0, 0}, 951868800},
    {{2024, 2, 29, 12, 0, 0}, 1709208000},
    {{2026, 12, 13, 23, 2, 39}, 1797202959},
    {{1900, 3, 1, 0, 0, 0}, -2203891200},
    {{1600, 2, 29, 6, 30, 15}, -11670974985},
    {{2100, 2, 28, 23, 59, 59}, 4107542399},
};

TEST(CalendarTime, SecondsSinceEpochMatchTimegm) {
    for (const Known& k : kKnown) {
        EXPECT_EQ(k.time.seconds_since_epoch(), k.seconds) << k.time.to_string();
        EXPECT_EQ(CalendarTime::from_seconds_since_epoch(k.seconds), k.time) << k.seconds;
    }
}

TEST(CalendarTime, EveryDayOfFourHundredYearsRoundTrips) {
    // One step a day (plus an odd number of seconds, to cover the time of day) from 1800 on: each
    // is one day after the last, and comes back to the same time.
    const int64_t start = CalendarTime{1800, 1, 1, 0, 0, 0}.seconds_since_epoch();
    CalendarTime previous = CalendarTime::from_seconds_since_epoch(start);
    for (int64_t day = 1; day < 146097; ++day) {
        const int64_t s = start + day * 86400 + (day * 7919) % 86400;
        const CalendarTime t = CalendarTime::from_seconds_since_epoch(s);
        ASSERT_EQ(t.seconds_since_epoch(), s) << t.to_string();
        const bool next_day =
            t.day == previous.day + 1 || (t.day == 1 && (t.month == previous.month % 12 + 1));
        ASSERT_TRUE(next_day) << previous.to_string() << " -> " << t.to_string();
        previous = t;
    }
}

TEST(CalendarTime, OffsetsAcrossMidnightAndYearEnd) {
    const CalendarTime local{2026, 12, 31, 20, 0, 0};
    EXPECT_EQ(CalendarTime::from_seconds_since_epoch(local.seconds_since_epoch() + 5 * 3600),
              (CalendarTime{2027, 1, 1, 1, 0, 0}));
    EXPECT_EQ(CalendarTime::from_seconds_since_epoch(local.seconds_since_epoch() - 21 * 3600),
              (CalendarTime{2026, 12, 30, 23, 0, 0}));
}

}  // namespace
}  // namespace radiance
