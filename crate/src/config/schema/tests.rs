use super::*;
use crate::config::presets::Preset;
use crate::task::start::Start;

/// The allowed text every message prints states the same range the checks use.
#[test]
fn allowed_text_matches_the_range() {
    for f in FIELDS.iter() {
        let Some(r) = f.range else { continue };
        let open = if r.min_open { '(' } else { '[' };
        let text = format!("{open}{}, {}]", r.min, r.max);
        if f.kind == Kind::Grid {
            let sides = format!("each {} to {} ", r.min, r.max);
            assert!(f.allowed.contains(&sides), "grid: {}", f.allowed);
        } else if f.flag == "epsilon-min" {
            assert_eq!(f.allowed, "[0, epsilon]");
        } else if f.flag == "scales" {
            assert!(f.allowed.ends_with(&text), "{}: {}", f.flag, f.allowed);
        } else {
            assert_eq!(f.allowed, text, "{}", f.flag);
        }
    }
}

#[test]
fn choice_fields_allow_exactly_the_enum_names() {
    for f in FIELDS.iter() {
        if let Kind::Choice(c) = f.kind {
            assert_eq!(f.allowed, c.names().join(", "), "{}", f.flag);
        }
    }
}

/// Every field of the JSON config is in the schema once, with the CLI spelling of its name.
#[test]
fn the_schema_covers_the_config_exactly() {
    let json = serde_json::to_value(Preset::Paper3x3.config()).unwrap();
    let mut keys: Vec<&str> = json
        .as_object()
        .unwrap()
        .keys()
        .map(|k| k.as_str())
        .collect();
    keys.sort_unstable();
    let mut fields: Vec<&str> = FIELDS.iter().filter(|f| f.config).map(|f| f.key).collect();
    fields.sort_unstable();
    assert_eq!(keys, fields);
    for f in FIELDS.iter() {
        assert_eq!(f.flag, f.key.replace('_', "-"));
        assert!(!f.help.is_empty() && !f.help.contains('\n'), "{}", f.flag);
    }
}

#[test]
fn numbers_are_decimal_only() {
    let alpha = field("alpha");
    assert_eq!(alpha.parse_real(" 0.5 "), Ok(0.5));
    assert_eq!(alpha.parse_real("5e-1"), Ok(0.5));
    for bad in ["0x1", "inf", "NaN", "", "1,5", "0.5.1", "½"] {
        let e = alpha.parse_real(bad).unwrap_err();
        assert_eq!(e.field(), "alpha", "{bad}");
        assert_eq!(e.allowed(), Some("(0, 1]"));
    }
    let runs = field("runs");
    assert_eq!(runs.parse_integer("1e3"), Ok(1000));
    assert!(runs.parse_integer("0x10").is_err());
    assert!(runs.parse_integer("2.5").is_err());
    assert!(runs.parse_integer("-1").is_err());
    let seed = field("seed");
    assert_eq!(seed.parse_integer("9007199254740991"), Ok(MAX_SEED));
    assert!(seed.parse_integer("9007199254740992").is_err());
}

#[test]
fn huge_numbers_print_short() {
    let e = field("reward-clean").parse_real("1e308").unwrap_err();
    assert_eq!(
        e.to_string(),
        "reward-clean: must be in [-1000, 1000], got 1e308"
    );
}

#[test]
fn cells_and_scales() {
    let objects = field("objects");
    assert_eq!(objects.parse_cells("none"), Ok(vec![]));
    assert_eq!(objects.parse_cells("4, 7"), Ok(vec![4, 7]));
    assert_eq!(objects.parse_cells("-1").unwrap_err().field(), "objects");
    let start = field("start");
    assert_eq!(start.parse_start(""), Ok(Start::Free));
    assert_eq!(start.parse_start(" none "), Ok(Start::Free));
    assert_eq!(start.parse_start("stay"), Ok(Start::Stay));
    assert_eq!(start.parse_start("3"), Ok(Start::Cell(3)));
    for bad in ["-1", "Stay", "+1", "1.0"] {
        let e = start.parse_start(bad).unwrap_err();
        assert_eq!(e.field(), "start");
        assert!(e.to_string().contains("none or stay"), "{e}");
    }
    assert_eq!(parse_scales("-0,0.1"), Ok(vec![-0.0, 0.1]));
    assert_eq!(parse_scales("0,5000").unwrap_err().field(), "scales");
    assert_eq!(parse_scales("0,x").unwrap_err().field(), "scales");
    let many = vec!["0.1"; 65].join(",");
    let e = parse_scales(&many).unwrap_err();
    assert_eq!(e.to_string(), "scales: give 1 to 64 scale factors, got 65");
    let e = parse_scales("0,1e308").unwrap_err();
    assert_eq!(
        e.to_string(),
        "scales: must be in [0, 1000] (each), got 1e308"
    );
}
