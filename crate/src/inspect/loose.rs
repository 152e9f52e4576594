//! A JSON value read without judging it: the few fields of a Q-table file whose wrong values
//! must be reported with their place in the file (`rows[3].arm`), not as a bare type error. It
//! deserializes from serde_json and from a JavaScript value alike, so the page's `JSON.parse`
//! can stand in for serde_json's parser in the wasm build.

use serde::de::{self, Deserializer, Visitor};
use serde::{Deserialize, Serialize, Serializer};
use std::fmt;

/// A string, a whole number from 0, or anything else (shown as its kind).
#[derive(Debug, Clone, PartialEq)]
pub enum Loose {
    /// A string.
    Text(String),
    /// A whole number from 0.
    Whole(u64),
    /// Any other value: a negative or fractional number, a boolean, `null`, a list, an object.
    Other(&'static str),
}

impl fmt::Display for Loose {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            // Quoted at most 80 characters long, control characters escaped: a file's text.
            Loose::Text(s) => f.write_str(&crate::fmt::quoted(s)),
            Loose::Whole(n) => write!(f, "{n}"),
            Loose::Other(kind) => write!(f, "{kind}"),
        }
    }
}

impl Serialize for Loose {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Loose::Text(t) => s.serialize_str(t),
            Loose::Whole(n) => s.serialize_u64(*n),
            Loose::Other(_) => s.serialize_unit(),
        }
    }
}

struct LooseVisitor;

impl<'de> Visitor<'de> for LooseVisitor {
    type Value = Loose;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Loose, E> {
        Ok(Loose::Text(v.to_string()))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Loose, E> {
        Ok(Loose::Whole(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Loose, E> {
        Ok(u64::try_from(v).map_or(Loose::Other("a negative number"), Loose::Whole))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Loose, E> {
        // JavaScript has only doubles: a whole one is a whole number.
        if v.fract() == 0.0 && (0.0..9.007_199_254_740_992e15).contains(&v) {
            Ok(Loose::Whole(v as u64))
        } else if v.fract() == 0.0 && v > 0.0 {
            Ok(Loose::Other("a whole number too large for any field"))
        } else {
            Ok(Loose::Other("a number that is not a whole one from 0"))
        }
    }

    fn visit_bool<E: de::Error>(self, _: bool) -> Result<Loose, E> {
        Ok(Loose::Other("a boolean"))
    }

    fn visit_unit<E: de::Error>(self) -> Result<Loose, E> {
        Ok(Loose::Other("null"))
    }

    fn visit_none<E: de::Error>(self) -> Result<Loose, E> {
        Ok(Loose::Other("null"))
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Loose, D::Error> {
        d.deserialize_any(self)
    }

    fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<Loose, A::Error> {
        while seq.next_element::<de::IgnoredAny>()?.is_some() {}
        Ok(Loose::Other("a list"))
    }

    fn visit_map<A: de::MapAccess<'de>>(self, mut map: A) -> Result<Loose, A::Error> {
        while map
            .next_entry::<de::IgnoredAny, de::IgnoredAny>()?
            .is_some()
        {}
        Ok(Loose::Other("an object"))
    }
}

impl<'de> Deserialize<'de> for Loose {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(LooseVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_anything_and_writes_text_and_numbers_back() {
        let read = |t: &str| serde_json::from_str::<Loose>(t).unwrap();
        assert_eq!(read("\"start\""), Loose::Text("start".into()));
        assert_eq!(read("7"), Loose::Whole(7));
        assert_eq!(read("-1"), Loose::Other("a negative number"));
        assert_eq!(
            read("1.5").to_string(),
            "a number that is not a whole one from 0"
        );
        assert_eq!(read("[1, [2]]"), Loose::Other("a list"));
        assert_eq!(read("{\"a\": {}}"), Loose::Other("an object"));
        assert_eq!(read("null"), Loose::Other("null"));
        assert_eq!(serde_json::to_string(&Loose::Whole(3)).unwrap(), "3");
        assert_eq!(
            serde_json::to_string(&Loose::Text("start".into())).unwrap(),
            "\"start\""
        );
    }
}
