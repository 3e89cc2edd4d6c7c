// SPDX-License-Identifier: Apache-2.0
// CalendarTime: the CAPDATE= and GMT= layout, and the arithmetic that relates the two.
#include <cstdio>

#include "radiance/info_header.hpp"

namespace radiance {
namespace {

constexpr int64_t kSecondsPerDay = 86400;
// Days from 0000-03-01 to 1970-01-01 in the proleptic Gregorian calendar.
constexpr int64_t kEpochFromMarchOfYearZero = 719468;
constexpr int64_t kDaysPer400Years = 146097;

// The floor of a / b for b > 0.
int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Days since 1970-01-01. Years are counted from March, so that the leap day ends a year and
// each 400-year era repeats exactly.
int64_t days_since_epoch(int64_t year, int month, int day) {
    const int64_t y = month <= 2 ? year - 1 : year;
    const int64_t era = floor_div(y, 400);
    const int64_t year_of_era = y - era * 400;
    const int64_t month_from_march = month > 2 ? month - 3 : month + 9;
    const int64_t day_of_year = (153 * month_from_march + 2) / 5 + day - 1;
    const int64_t day_of_era =
        year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
    return era * kDaysPer400Years + day_of_era - kEpochFromMarchOfYearZero;
}

}  // namespace

bool CalendarTime::operator==(const CalendarTime& o) const {
    return year == o.year && month == o.month && day == o.day && hour == o.hour &&
           minute == o.minute && second == o.second;
}

std::string CalendarTime::to_string() const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%04d:%02d:%02d %02d:%02d:%02d", year, month, day, hour, minute,
                  second);
    return buf;
}

std::optional<CalendarTime> CalendarTime::parse(const std::string& text) {
    CalendarTime t;
    char tail = 0;
    const int n = std::sscanf(text.c_str(), " %d:%d:%d %d:%d:%d %c", &t.year, &t.month, &t.day,
                              &t.hour, &t.minute, &t.second, &tail);
    if (n != 6) return std::nullopt;
    if (t.month < 1 || t.month > 12 || t.day < 1 || t.day > 31 || t.hour < 0 || t.hour > 24 ||
        t.minute < 0 || t.minute > 59 || t.second < 0 || t.second > 60)
        return std::nullopt;
    return t;
}

int64_t CalendarTime::seconds_since_epoch() const {
    return days_since_epoch(year, month, day) * kSecondsPerDay + int64_t(hour) * 3600 +
           int64_t(minute) * 60 + second;
}

CalendarTime CalendarTime::from_seconds_since_epoch(int64_t seconds) {
    const int64_t days = floor_div(seconds, kSecondsPerDay) + kEpochFromMarchOfYearZero;
    const int64_t rest = seconds - (days - kEpochFromMarchOfYearZero) * kSecondsPerDay;
    const int64_t era = floor_div(days, kDaysPer400Years);
    const int64_t day_of_era = days - era * kDaysPer400Years;
    const int64_t year_of_era =
        (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
    const int64_t day_of_year =
        day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    const int64_t month_from_march = (5 * day_of_year + 2) / 153;
    CalendarTime t;
    t.day = static_cast<int>(day_of_year - (153 * month_from_march + 2) / 5 + 1);
    t.month = static_cast<int>(month_from_march < 10 ? month_from_march + 3 : month_from_march - 9);
    t.year = static_cast<int>(year_of_era + era * 400 + (t.month <= 2 ? 1 : 0));
    t.hour = static_cast<int>(rest / 3600);
    t.minute = static_cast<int>(rest / 60 % 60);
    t.second = static_cast<int>(rest % 60);
    return t;
}

}  // namespace radiance
