//! Figures per cache level (the report's counters, the chip's area and energy): one entry per
//! row of [`CACHE_LEVELS`], written into the enclosing JSON object as one property per level
//! (`"l1": ..., "l2": ...`, flattened) and printed as `L1 x, L2 y`. A level has an entry when it
//! is required or on the chip, so a level the config lacks adds nothing to the report, and a new
//! row of the table appears in `--stats-json`, its schema, the text and the area and energy
//! without a line here.

use crate::config::{CACHE_LEVEL_COUNT, CACHE_LEVELS, CacheLevel};
use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;
use std::borrow::Cow;
use std::fmt::Debug;
use std::marker::PhantomData;

/// What a [`PerLevel`] holds: the value and how the schema describes a level's property.
pub trait LevelFigure {
    /// One level's value.
    type Value: Serialize + JsonSchema + Clone + Debug + PartialEq;
    /// The schema's description of a level's property.
    fn description(level: &CacheLevel) -> String;
    /// Whether the required levels are required properties (a figure that is always there).
    const REQUIRED: bool;
}

/// One [`LevelFigure`] per cache level, indexed like [`CACHE_LEVELS`]; `None`: no entry.
pub struct PerLevel<F: LevelFigure> {
    /// Per level.
    pub values: [Option<F::Value>; CACHE_LEVEL_COUNT],
    figure: PhantomData<fn() -> F>,
}

impl<F: LevelFigure> PerLevel<F> {
    /// No entries.
    pub fn none() -> Self {
        PerLevel { values: std::array::from_fn(|_| None), figure: PhantomData }
    }
    /// `f(level)` for the levels `has` says have an entry.
    pub fn from_fn(mut has: impl FnMut(usize) -> bool, mut f: impl FnMut(usize) -> F::Value) -> Self {
        PerLevel { values: std::array::from_fn(|i| has(i).then(|| f(i))), figure: PhantomData }
    }
    /// The entries: level row and value, nearest the TM first.
    pub fn iter(&self) -> impl Iterator<Item = (&'static CacheLevel, &F::Value)> {
        CACHE_LEVELS.iter().zip(&self.values).filter_map(|(l, v)| v.as_ref().map(|v| (l, v)))
    }
    /// A level's entry.
    pub fn get(&self, level: usize) -> Option<&F::Value> {
        self.values[level].as_ref()
    }
}

impl<F: LevelFigure> Clone for PerLevel<F> {
    fn clone(&self) -> Self {
        PerLevel { values: self.values.clone(), figure: PhantomData }
    }
}

impl<F: LevelFigure> Copy for PerLevel<F> where F::Value: Copy {}

impl<F: LevelFigure> PartialEq for PerLevel<F> {
    fn eq(&self, o: &Self) -> bool {
        self.values == o.values
    }
}

impl<F: LevelFigure> Debug for PerLevel<F> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_map().entries(self.iter().map(|(l, v)| (l.key, v))).finish()
    }
}

impl<F: LevelFigure> Default for PerLevel<F> {
    fn default() -> Self {
        PerLevel::none()
    }
}

impl<F: LevelFigure> Serialize for PerLevel<F> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        for (l, v) in self.iter() {
            m.serialize_entry(l.key, v)?;
        }
        m.end()
    }
}

impl<F: LevelFigure> JsonSchema for PerLevel<F> {
    fn schema_name() -> Cow<'static, str> {
        "PerLevel".into()
    }
    fn inline_schema() -> bool {
        true
    }
    fn json_schema(g: &mut SchemaGenerator) -> Schema {
        let mut properties = serde_json::Map::new();
        let mut required = vec![];
        for l in &CACHE_LEVELS {
            // the description first, as the derived schemas have it
            let mut p = serde_json::Map::new();
            p.insert("description".into(), F::description(l).into());
            if let serde_json::Value::Object(o) = g.subschema_for::<F::Value>().to_value() {
                p.extend(o);
            }
            properties.insert(l.key.into(), p.into());
            if F::REQUIRED && l.required {
                required.push(serde_json::Value::from(l.key));
            }
        }
        let mut o = serde_json::Map::new();
        o.insert("type".into(), "object".into());
        o.insert("properties".into(), properties.into());
        if !required.is_empty() {
            o.insert("required".into(), required.into());
        }
        Schema::from(o)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{L1, L2};

    #[derive(Clone, Copy, Debug, Default, PartialEq)]
    struct Count;

    impl LevelFigure for Count {
        type Value = u32;
        fn description(l: &CacheLevel) -> String {
            format!("{} count.", l.name)
        }
        const REQUIRED: bool = true;
    }

    #[derive(Serialize, JsonSchema)]
    struct Doc {
        before: u32,
        #[serde(flatten)]
        caches: PerLevel<Count>,
        after: u32,
    }

    #[test]
    fn entries_are_properties_in_place_and_absent_levels_write_nothing() {
        let doc = Doc { before: 1, caches: PerLevel::from_fn(|i| i == L2, |i| 10 + i as u32), after: 2 };
        assert_eq!(serde_json::to_string(&doc).unwrap(), r#"{"before":1,"l2":11,"after":2}"#);
        let all = PerLevel::<Count>::from_fn(|_| true, |i| i as u32);
        assert_eq!(all.iter().map(|(l, v)| (l.key, *v)).collect::<Vec<_>>(), CACHE_LEVELS.iter().enumerate().map(|(i, l)| (l.key, i as u32)).collect::<Vec<_>>());
        assert_eq!((all.get(L1), PerLevel::<Count>::none().get(L1)), (Some(&0), None));
        assert_eq!(format!("{:?}", doc.caches), r#"{"l2": 11}"#);
    }

    #[test]
    fn the_schema_has_every_level_and_requires_the_required_ones() {
        let schema = serde_json::to_value(schemars::schema_for!(Doc)).unwrap();
        for l in &CACHE_LEVELS {
            let p = &schema["properties"][l.key];
            assert_eq!(p["description"], format!("{} count.", l.name));
            assert_eq!(p["type"], "integer");
            let required = schema["required"].as_array().unwrap().iter().any(|r| r == l.key);
            assert_eq!(required, l.required, "{}", l.key);
        }
    }
}
