//! TOML tables only where tables belong (issue 26).
//!
//! serde's derived `Deserialize` of a struct accepts a sequence as well as
//! a map, filling the fields by position: `solver = [5e-5]` would set the
//! solver's step, `track = [1.0, 2.0]` Young's modulus to 1 Pa, and
//! `contact = []` would pass, all past `deny_unknown_fields`. [`from_str`]
//! deserializes through `Strict`, a wrapper of toml's deserializer that
//! refuses a sequence wherever a struct (or a struct variant, or a map) is
//! expected and names the key: `solver: expected a table, found an array`. The
//! error is toml's own, raised inside the value, so it carries the value's
//! span (and the scenario loader's message its line). Everything else is
//! passed through unchanged, so every struct of every file format is
//! covered without a list of table keys to keep in step with the types.

use serde::de::{self, DeserializeSeed, Deserializer, EnumAccess, MapAccess, SeqAccess, VariantAccess, Visitor};
use std::cell::RefCell;
use std::fmt;
use std::rc::Rc;

/// Deserializes `T` from TOML `text`, refusing an array for a table.
pub fn from_str<T: de::DeserializeOwned>(text: &str) -> Result<T, toml::de::Error> {
    T::deserialize(Strict { inner: toml::Deserializer::new(text), path: None, key: None })
}

/// Where a value sits: a chain of keys and 1-based indices, formatted
/// only for an error (most values never need it).
enum Segment {
    Key(String),
    Index(usize),
}

struct PathNode {
    parent: Path,
    segment: Segment,
}

type Path = Option<Rc<PathNode>>;

fn child(parent: &Path, segment: Segment) -> Path {
    Some(Rc::new(PathNode { parent: parent.clone(), segment }))
}

/// `a.b[2].c`, as the scenario loader names keys.
fn path_text(path: &Path) -> String {
    let mut segments = Vec::new();
    let mut node = path.as_deref();
    while let Some(n) = node {
        segments.push(&n.segment);
        node = n.parent.as_deref();
    }
    let mut text = String::new();
    for s in segments.into_iter().rev() {
        match s {
            Segment::Key(k) if text.is_empty() => text.push_str(k),
            Segment::Key(k) => {
                text.push('.');
                text.push_str(k);
            }
            Segment::Index(i) => text.push_str(&format!("[{i}]")),
        }
    }
    text
}

/// Receives the text of a map key as it is deserialized.
type KeySlot = Rc<RefCell<Option<String>>>;

/// A deserializer whose structs refuse sequences; `key` set while it
/// deserializes a map key.
struct Strict<D> {
    inner: D,
    path: Path,
    key: Option<KeySlot>,
}

impl<D> Strict<D> {
    fn visit<V>(path: Path, key: Option<KeySlot>, visitor: V, table_expected: bool) -> Visit<V> {
        Visit { visitor, path, key, table_expected }
    }
}

macro_rules! forward_deserialize {
    ($($method:ident($($arg:ident: $ty:ty),*);)*) => {
        $(
            fn $method<V: Visitor<'de>>(self, $($arg: $ty,)* visitor: V) -> Result<V::Value, D::Error> {
                self.inner.$method($($arg,)* Self::visit(self.path, self.key, visitor, false))
            }
        )*
    };
}

impl<'de, D: Deserializer<'de>> Deserializer<'de> for Strict<D> {
    type Error = D::Error;

    forward_deserialize! {
        deserialize_any(); deserialize_bool(); deserialize_i8(); deserialize_i16(); deserialize_i32();
        deserialize_i64(); deserialize_i128(); deserialize_u8(); deserialize_u16(); deserialize_u32();
        deserialize_u64(); deserialize_u128(); deserialize_f32(); deserialize_f64(); deserialize_char();
        deserialize_str(); deserialize_string(); deserialize_bytes(); deserialize_byte_buf();
        deserialize_option(); deserialize_unit(); deserialize_unit_struct(name: &'static str);
        deserialize_newtype_struct(name: &'static str); deserialize_seq(); deserialize_tuple(len: usize);
        deserialize_tuple_struct(name: &'static str, len: usize); deserialize_identifier();
        deserialize_ignored_any();
        deserialize_enum(name: &'static str, variants: &'static [&'static str]);
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, D::Error> {
        self.inner.deserialize_struct(name, fields, Self::visit(self.path, self.key, visitor, true))
    }

    /// A map (`toml::Table`, a sweep's `[base]`) refuses an array anyway;
    /// refused here, the message names the key as a struct's does.
    fn deserialize_map<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, D::Error> {
        self.inner.deserialize_map(Self::visit(self.path, self.key, visitor, true))
    }

    fn is_human_readable(&self) -> bool {
        self.inner.is_human_readable()
    }
}

/// A visitor that hands the wrapper on to whatever it is given to read
/// further, and refuses a sequence when a table is expected.
struct Visit<V> {
    visitor: V,
    path: Path,
    key: Option<KeySlot>,
    table_expected: bool,
}

impl<V> Visit<V> {
    fn record(&self, key: &str) {
        if let Some(slot) = &self.key {
            *slot.borrow_mut() = Some(crate::error::clip(key));
        }
    }
}

macro_rules! forward_visit {
    ($($method:ident($ty:ty);)*) => {
        $(
            fn $method<E: de::Error>(self, v: $ty) -> Result<Self::Value, E> {
                self.visitor.$method(v)
            }
        )*
    };
}

impl<'de, V: Visitor<'de>> Visitor<'de> for Visit<V> {
    type Value = V::Value;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.visitor.expecting(f)
    }

    forward_visit! {
        visit_bool(bool); visit_i8(i8); visit_i16(i16); visit_i32(i32); visit_i64(i64); visit_i128(i128);
        visit_u8(u8); visit_u16(u16); visit_u32(u32); visit_u64(u64); visit_u128(u128); visit_f32(f32);
        visit_f64(f64); visit_char(char); visit_bytes(&[u8]); visit_borrowed_bytes(&'de [u8]);
        visit_byte_buf(Vec<u8>);
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
        self.record(v);
        self.visitor.visit_str(v)
    }

    fn visit_borrowed_str<E: de::Error>(self, v: &'de str) -> Result<Self::Value, E> {
        self.record(v);
        self.visitor.visit_borrowed_str(v)
    }

    fn visit_string<E: de::Error>(self, v: String) -> Result<Self::Value, E> {
        self.record(&v);
        self.visitor.visit_string(v)
    }

    fn visit_none<E: de::Error>(self) -> Result<Self::Value, E> {
        self.visitor.visit_none()
    }

    fn visit_unit<E: de::Error>(self) -> Result<Self::Value, E> {
        self.visitor.visit_unit()
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        self.visitor.visit_some(Strict { inner: d, path: self.path, key: None })
    }

    fn visit_newtype_struct<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        self.visitor.visit_newtype_struct(Strict { inner: d, path: self.path, key: None })
    }

    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Self::Value, A::Error> {
        if self.table_expected {
            let key = path_text(&self.path);
            let at = if key.is_empty() { String::new() } else { format!("{key}: ") };
            return Err(de::Error::custom(format!("{at}expected a table, found an array")));
        }
        self.visitor.visit_seq(Seq { seq, path: self.path, index: 0 })
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Self::Value, A::Error> {
        self.visitor.visit_map(Map { map, path: self.path, key: None })
    }

    fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<Self::Value, A::Error> {
        self.visitor.visit_enum(Enum { data, path: self.path })
    }
}

/// A seed whose value is read through the wrapper at `path`.
struct Seed<S> {
    seed: S,
    path: Path,
    key: Option<KeySlot>,
}

impl<'de, S: DeserializeSeed<'de>> DeserializeSeed<'de> for Seed<S> {
    type Value = S::Value;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<S::Value, D::Error> {
        self.seed.deserialize(Strict { inner: d, path: self.path, key: self.key })
    }
}

struct Seq<A> {
    seq: A,
    path: Path,
    index: usize,
}

impl<'de, A: SeqAccess<'de>> SeqAccess<'de> for Seq<A> {
    type Error = A::Error;

    fn next_element_seed<S: DeserializeSeed<'de>>(&mut self, seed: S) -> Result<Option<S::Value>, A::Error> {
        self.index += 1;
        self.seq.next_element_seed(Seed { seed, path: child(&self.path, Segment::Index(self.index)), key: None })
    }

    fn size_hint(&self) -> Option<usize> {
        self.seq.size_hint()
    }
}

/// A table's entries; `key` the last key read, for its value's path.
struct Map<A> {
    map: A,
    path: Path,
    key: Option<String>,
}

impl<'de, A: MapAccess<'de>> MapAccess<'de> for Map<A> {
    type Error = A::Error;

    fn next_key_seed<K: DeserializeSeed<'de>>(&mut self, seed: K) -> Result<Option<K::Value>, A::Error> {
        let slot = KeySlot::default();
        let key = self.map.next_key_seed(Seed { seed, path: self.path.clone(), key: Some(slot.clone()) })?;
        self.key = slot.take();
        Ok(key)
    }

    fn next_value_seed<S: DeserializeSeed<'de>>(&mut self, seed: S) -> Result<S::Value, A::Error> {
        let path = child(&self.path, Segment::Key(self.key.take().unwrap_or_default()));
        self.map.next_value_seed(Seed { seed, path, key: None })
    }

    fn size_hint(&self) -> Option<usize> {
        self.map.size_hint()
    }
}

struct Enum<A> {
    data: A,
    path: Path,
}

impl<'de, A: EnumAccess<'de>> EnumAccess<'de> for Enum<A> {
    type Error = A::Error;
    type Variant = Variant<A::Variant>;

    fn variant_seed<S: DeserializeSeed<'de>>(self, seed: S) -> Result<(S::Value, Self::Variant), A::Error> {
        let (value, variant) = self.data.variant_seed(Seed { seed, path: self.path.clone(), key: None })?;
        Ok((value, Variant { variant, path: self.path }))
    }
}

struct Variant<A> {
    variant: A,
    path: Path,
}

impl<'de, A: VariantAccess<'de>> VariantAccess<'de> for Variant<A> {
    type Error = A::Error;

    fn unit_variant(self) -> Result<(), A::Error> {
        self.variant.unit_variant()
    }

    fn newtype_variant_seed<S: DeserializeSeed<'de>>(self, seed: S) -> Result<S::Value, A::Error> {
        self.variant.newtype_variant_seed(Seed { seed, path: self.path, key: None })
    }

    fn tuple_variant<V: Visitor<'de>>(self, len: usize, visitor: V) -> Result<V::Value, A::Error> {
        self.variant.tuple_variant(len, Visit { visitor, path: self.path, key: None, table_expected: false })
    }

    fn struct_variant<V: Visitor<'de>>(self, fields: &'static [&'static str], visitor: V) -> Result<V::Value, A::Error> {
        self.variant.struct_variant(fields, Visit { visitor, path: self.path, key: None, table_expected: true })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Deserialize, Debug, PartialEq, Default)]
    #[serde(deny_unknown_fields, default)]
    struct Inner {
        step: f64,
        order: u32,
    }

    #[derive(Deserialize, Debug, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Outer {
        #[serde(default)]
        inner: Inner,
        list: Option<Vec<Inner>>,
        numbers: Option<Vec<f64>>,
        table: Option<toml::Table>,
    }

    #[test]
    fn tables_are_read_as_before_and_arrays_refused_for_them() {
        let ok: Outer = from_str("numbers = [1.0, 2.0]\n[inner]\nstep = 0.5\n[[list]]\norder = 3\n[table]\nx = [[1], [2]]\n").unwrap();
        assert_eq!(ok.inner, Inner { step: 0.5, order: 0 });
        assert_eq!(ok.list, Some(vec![Inner { step: 0.0, order: 3 }]));
        assert_eq!(ok.numbers, Some(vec![1.0, 2.0]));
        assert_eq!(ok.table.unwrap()["x"].as_array().map(Vec::len), Some(2));
        // The derived struct itself would take them by position.
        assert!(toml::from_str::<Outer>("inner = [0.5, 3]").is_ok());
        for (text, key) in [("inner = [0.5, 3]", "inner"), ("inner = []", "inner"), ("[[inner]]\nstep = 1.0", "inner"), ("list = [[1.0]]", "list[1]"), ("list = [{}, []]", "list[2]"), ("table = [1]", "table")] {
            let e = from_str::<Outer>(text).unwrap_err();
            assert_eq!(e.message(), format!("{key}: expected a table, found an array"), "{text}");
            assert!(e.span().is_some(), "{text}: the error has a place");
        }
    }
}
