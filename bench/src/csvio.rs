//! The CSV of `eval`: one column per flat input slot, with a header.

use agaa_math::registry::Entry;

/// Parses `text` into input rows of `entry`. Columns are matched by header
/// name in any order; a missing or unknown column, an unparsable number, a
/// u32 column holding a non-integer, or no data rows are errors that say
/// where.
pub fn parse_input(entry: &Entry, text: &str, allow_non_finite: bool) -> Result<Vec<Vec<f64>>, String> {
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or("the input is empty: expected a header line")?;
    let header: Vec<&str> = header.split(',').map(str::trim).collect();
    let names = entry.input_names();
    let is_u32 = entry.input_is_u32();
    let mut column_of = Vec::with_capacity(names.len());
    for n in &names {
        match header.iter().position(|h| h == n) {
            Some(c) => column_of.push(c),
            None => return Err(format!("missing column `{n}` (`{}` takes: {})", entry.name, names.join(","))),
        }
    }
    if let Some(extra) = header.iter().find(|h| !names.iter().any(|n| n == *h)) {
        return Err(format!("unknown column `{extra}` (`{}` takes: {})", entry.name, names.join(",")));
    }
    let mut rows = Vec::new();
    for (line_no, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != header.len() {
            return Err(format!("line {}: {} fields, the header has {}", line_no + 1, fields.len(), header.len()));
        }
        let mut row = Vec::with_capacity(names.len());
        for (k, &c) in column_of.iter().enumerate() {
            let f = fields[c];
            let x =
                parse_value(f, is_u32[k]).map_err(|m| format!("line {}, column `{}`: {m}", line_no + 1, names[k]))?;
            if !is_u32[k] && !allow_non_finite && !(x as f32).is_finite() {
                return Err(format!(
                    "line {}, column `{}`: `{f}` is not a finite f32 (GPU targets assume finite math)",
                    line_no + 1,
                    names[k]
                ));
            }
            row.push(x);
        }
        rows.push(row);
    }
    if rows.is_empty() {
        return Err("no data rows after the header".into());
    }
    Ok(rows)
}

/// Parses one input value. An f32 slot takes a decimal (`0.25`, `1e-3`,
/// `inf`, `NaN`), a hex float (`0x1.8p-3`, `-0x1p-126`: C's `%a`) or an f32
/// bit pattern (`0x3e800000`: `0x` and exactly eight hex digits, no `p`), so
/// a value printed as bits reads back bit for bit, NaN payloads included.
/// A `u32` slot takes a whole number in decimal (`3`, `3.0`) or `0x` hex.
pub fn parse_value(text: &str, is_u32: bool) -> Result<f64, String> {
    let (neg, body) = match text.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, text.strip_prefix('+').unwrap_or(text)),
    };
    let hex = body.strip_prefix("0x").or_else(|| body.strip_prefix("0X"));
    if is_u32 {
        let v = match hex {
            Some(h) if !neg => u32::from_str_radix(h, 16).ok(),
            // A whole number, also as a float (`3.0`, `1e3`).
            None if !neg => {
                body.parse::<f64>().ok().filter(|x| x.fract() == 0.0 && *x <= u32::MAX as f64).map(|x| x as u32)
            }
            _ => None,
        };
        return v.map(f64::from).ok_or_else(|| format!("`{text}` is not a u32"));
    }
    let x = match hex {
        Some(h) if h.contains(['p', 'P']) => parse_hex_float(h),
        Some(h) if h.len() == 8 => u32::from_str_radix(h, 16).ok().map(|b| f32::from_bits(b) as f64),
        Some(_) => None,
        None => body.parse::<f64>().ok(),
    };
    let x = x.ok_or_else(|| {
        format!("`{text}` is not a number (decimal, a hex float such as 0x1.8p-3, or f32 bits such as 0x3f800000)")
    })?;
    Ok(if neg { -x } else { x })
}

/// A hex float's digits after `0x`: `h.hhhp±d`, exact in f64 for up to 13
/// fraction digits (every f32 and f64 `%a` spelling).
fn parse_hex_float(h: &str) -> Option<f64> {
    let (mantissa, exp) = h.split_once(['p', 'P'])?;
    let exp: i32 = exp.parse().ok()?;
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    if int.is_empty() && frac.is_empty() || frac.len() > 13 || int.len() > 1 {
        return None;
    }
    let digits = |s: &str| if s.is_empty() { Some(0) } else { u64::from_str_radix(s, 16).ok() };
    let m = (digits(int)? << (4 * frac.len())) | digits(frac)?;
    // m · 2^(exp − 4·frac) in two steps, so neither factor over- or underflows
    // before the product does.
    let e = exp - 4 * frac.len() as i32;
    let half = e / 2;
    Some(m as f64 * 2f64.powi(half) * 2f64.powi(e - half))
}

/// Formats output rows: the header, then one line per row. f32 results are
/// written in their shortest round-trip form (`f64` for the reference),
/// u32 results as integers.
pub fn format_output(entry: &Entry, rows: &[Vec<f64>], f64_values: bool) -> String {
    let is_u32 = entry.output.slot_is_u32();
    let mut out = entry.output_names().join(",");
    out.push('\n');
    for row in rows {
        let cells: Vec<String> = row
            .iter()
            .zip(&is_u32)
            .map(|(&x, &u)| {
                if u {
                    format!("{}", x as u64)
                } else if f64_values {
                    format!("{x:?}")
                } else {
                    format!("{:?}", x as f32)
                }
            })
            .collect();
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// Writes `contents` to `path` whole or not at all: a temporary file in the
/// same folder, then a rename over the target.
pub fn write_atomic(path: &std::path::Path, contents: &str) -> Result<(), String> {
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(std::path::Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let name = path.file_name().ok_or_else(|| format!("{} is not a file path", path.display()))?;
    let tmp = dir.join(format!(".{}.tmp-{}", name.to_string_lossy(), std::process::id()));
    std::fs::write(&tmp, contents).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        format!("cannot replace {}: {e}", path.display())
    })
}
