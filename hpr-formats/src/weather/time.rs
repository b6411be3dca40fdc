//! Times as weather files give them: ISO 8601 dates in UTC, and CF time units
//! (`hours since 1900-01-01 00:00:00.0`), both as seconds since 1970-01-01T00:00Z.

use hpr_api::{HprError, Result};

/// Days from 1970-01-01 to the proleptic Gregorian date `year`-`month`-`day`: the count of days
/// in whole 400-year eras (146 097 each) and the day of the era, with the year starting in
/// March so the leap day is its last (the civil-from-days arithmetic of the Gregorian rules).
fn days_from_civil(year: i64, month: i64, day: i64) -> i64 {
    let year = if month <= 2 { year - 1 } else { year };
    let era = year.div_euclid(400);
    let year_of_era = year - era * 400;
    let month_from_march = (month + 9) % 12;
    let day_of_year = (153 * month_from_march + 2) / 5 + day - 1;
    let day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
    era * 146_097 + day_of_era - 719_468
}

/// The inverse of [`days_from_civil`]: (year, month, day).
fn civil_from_days(days: i64) -> (i64, i64, i64) {
    let shifted = days + 719_468;
    let era = shifted.div_euclid(146_097);
    let day_of_era = shifted - era * 146_097;
    let year_of_era = (day_of_era - day_of_era / 1_460 + day_of_era / 36_524 - day_of_era / 146_096) / 365;
    let day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    let month_from_march = (5 * day_of_year + 2) / 153;
    let day = day_of_year - (153 * month_from_march + 2) / 5 + 1;
    let month = if month_from_march < 10 { month_from_march + 3 } else { month_from_march - 9 };
    let year = year_of_era + era * 400 + i64::from(month <= 2);
    (year, month, day)
}

/// Seconds since 1970-01-01T00:00Z of an ISO 8601 date and time in UTC: `2020-02-22T13:00Z`,
/// `2020-02-22T13:00:00Z`, `2020-02-22 13:00`, `2020-02-22T13:00:00+00:00` or a date alone
/// (midnight). A zone other than UTC is refused, so a time is never shifted unseen.
pub fn parse_iso8601_utc(text: &str) -> Result<f64> {
    let refuse = |why: &str| {
        HprError::invalid(format!("expected a UTC time such as 2020-02-22T13:00Z (ISO 8601), found `{text}`: {why}"))
    };
    let trimmed = text.trim();
    let (date, time) = match trimmed.find(['T', 't', ' ']) {
        Some(at) => (&trimmed[..at], &trimmed[at + 1..]),
        None => (trimmed, ""),
    };
    let time = time
        .strip_suffix(['Z', 'z'])
        .or_else(|| time.strip_suffix("+00:00"))
        .or_else(|| time.strip_suffix("+00"))
        .unwrap_or(time);
    if time.contains(['+', '-']) {
        return Err(refuse("only UTC is taken (end the time with Z)"));
    }
    let numbers = |part: &str, what: &str| -> Result<Vec<f64>> {
        part.split(':')
            .map(|field| field.parse::<f64>().map_err(|_| refuse(&format!("the {what} is not numbers"))))
            .collect()
    };
    let date_fields: Vec<&str> = date.split('-').collect();
    let [year, month, day] = date_fields.as_slice() else {
        return Err(refuse("the date is not year-month-day"));
    };
    let parse_int =
        |field: &str, what: &str| field.parse::<i64>().map_err(|_| refuse(&format!("the {what} is not a number")));
    let (year, month, day) = (parse_int(year, "year")?, parse_int(month, "month")?, parse_int(day, "day")?);
    if !(1..=12).contains(&month)
        || !(1..=31).contains(&day)
        || civil_from_days(days_from_civil(year, month, day)) != (year, month, day)
    {
        return Err(refuse("no such date"));
    }
    let clock = if time.is_empty() { vec![0.0] } else { numbers(time, "time of day")? };
    let (hours, minutes, seconds) = match clock.as_slice() {
        [h] => (*h, 0.0, 0.0),
        [h, m] => (*h, *m, 0.0),
        [h, m, s] => (*h, *m, *s),
        _ => return Err(refuse("the time of day is not hours:minutes:seconds")),
    };
    if !(0.0..24.0).contains(&hours) || !(0.0..60.0).contains(&minutes) || !(0.0..61.0).contains(&seconds) {
        return Err(refuse("the time of day is out of range"));
    }
    Ok(days_from_civil(year, month, day) as f64 * 86_400.0 + hours * 3_600.0 + minutes * 60.0 + seconds)
}

/// `seconds` since 1970 as `2020-02-22T13:00Z` (with seconds when they are not whole minutes).
pub fn format_utc(seconds: f64) -> String {
    let whole = seconds.round() as i64;
    let (days, of_day) = (whole.div_euclid(86_400), whole.rem_euclid(86_400));
    let (year, month, day) = civil_from_days(days);
    let (hour, minute, second) = (of_day / 3_600, of_day % 3_600 / 60, of_day % 60);
    if second == 0 {
        format!("{year:04}-{month:02}-{day:02}T{hour:02}:{minute:02}Z")
    } else {
        format!("{year:04}-{month:02}-{day:02}T{hour:02}:{minute:02}:{second:02}Z")
    }
}

/// The CF time units `<unit> since <date> [<time>]` (CF Conventions 1.11, section 4.4) as
/// (seconds per unit, the epoch in seconds since 1970). Units are seconds, minutes, hours or days.
pub fn parse_cf_time_units(units: &str) -> Result<(f64, f64)> {
    let refuse =
        || HprError::invalid(format!("expected time units such as `hours since 1900-01-01 00:00:00`, found `{units}`"));
    let (unit, epoch) = units.split_once(" since ").ok_or_else(refuse)?;
    let seconds_per_unit = match unit.trim().to_lowercase().as_str() {
        "seconds" | "second" | "secs" | "sec" | "s" => 1.0,
        "minutes" | "minute" | "mins" | "min" => 60.0,
        "hours" | "hour" | "hrs" | "hr" | "h" => 3_600.0,
        "days" | "day" | "d" => 86_400.0,
        _ => return Err(refuse()),
    };
    // CF writes `1900-01-01 00:00:00.0`, sometimes with a zone `UTC` or `Z` after it.
    let epoch = epoch.trim().trim_end_matches("UTC").trim_end_matches(" 0:00").trim();
    let epoch_s = parse_iso8601_utc(epoch).map_err(|_| refuse())?;
    Ok((seconds_per_unit, epoch_s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iso_times_are_seconds_since_1970_in_utc() {
        assert_eq!(parse_iso8601_utc("1970-01-01").unwrap(), 0.0);
        // 2020-02-22T13:00Z: 18 314 days and 13 hours after the epoch.
        assert_eq!(parse_iso8601_utc("2020-02-22T13:00Z").unwrap(), 18_314.0 * 86_400.0 + 13.0 * 3_600.0);
        for same in ["2020-02-22T13:00:00Z", "2020-02-22 13:00", "2020-02-22T13:00:00+00:00", "2020-02-22T13"] {
            assert_eq!(parse_iso8601_utc(same).unwrap(), parse_iso8601_utc("2020-02-22T13:00Z").unwrap(), "{same}");
        }
        assert_eq!(parse_iso8601_utc("1900-01-01").unwrap(), -2_208_988_800.0);
        assert_eq!(format_utc(parse_iso8601_utc("2024-02-29T23:59:30Z").unwrap()), "2024-02-29T23:59:30Z");
        assert_eq!(format_utc(1_665_655_200.0), "2022-10-13T10:00Z");
    }

    #[test]
    fn bad_times_say_what_was_expected() {
        assert_eq!(
            parse_iso8601_utc("2020-02-30T13:00Z").unwrap_err().to_string(),
            "expected a UTC time such as 2020-02-22T13:00Z (ISO 8601), found `2020-02-30T13:00Z`: no such date"
        );
        assert_eq!(
            parse_iso8601_utc("2020-02-22T13:00+02:00").unwrap_err().to_string(),
            "expected a UTC time such as 2020-02-22T13:00Z (ISO 8601), found `2020-02-22T13:00+02:00`: only UTC is taken (end the time with Z)"
        );
        assert!(parse_iso8601_utc("noon").is_err());
        assert!(parse_iso8601_utc("2020-02-22T25:00Z").is_err());
    }

    #[test]
    fn cf_units_give_the_scale_and_the_epoch() {
        assert_eq!(parse_cf_time_units("hours since 1900-01-01 00:00:00.0").unwrap(), (3_600.0, -2_208_988_800.0));
        assert_eq!(parse_cf_time_units("seconds since 1970-01-01").unwrap(), (1.0, 0.0));
        assert_eq!(
            parse_cf_time_units("fortnights since 1970-01-01").unwrap_err().to_string(),
            "expected time units such as `hours since 1900-01-01 00:00:00`, found `fortnights since 1970-01-01`"
        );
    }
}
