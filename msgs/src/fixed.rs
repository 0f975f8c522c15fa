//! Fixed-size arrays (`float64[36]`) of any length on the wire.
//!
//! CDR writes a fixed array as its elements with no length prefix, which is what serde's
//! tuple form gives; serde only implements it for arrays up to 32 elements, so covariance
//! matrices (36) need this wrapper.
use std::fmt;
use std::marker::PhantomData;

use serde::de::{Error, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::RosFieldType;

/// `[T; N]` serialized as a CDR fixed array.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedArray<T, const N: usize>(pub [T; N]);

impl<T: Default + Copy, const N: usize> Default for FixedArray<T, N> {
    fn default() -> Self {
        FixedArray([T::default(); N])
    }
}

impl<T: Serialize, const N: usize> Serialize for FixedArray<T, N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(N)?;
        for x in &self.0 {
            t.serialize_element(x)?;
        }
        t.end()
    }
}

impl<'de, T: Deserialize<'de> + Default + Copy, const N: usize> Deserialize<'de> for FixedArray<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T, const N: usize>(PhantomData<T>);
        impl<'de, T: Deserialize<'de> + Default + Copy, const N: usize> Visitor<'de> for V<T, N> {
            type Value = FixedArray<T, N>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                write!(f, "an array of {N} elements")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
                let mut out = [T::default(); N];
                for (i, slot) in out.iter_mut().enumerate() {
                    *slot = seq.next_element()?.ok_or_else(|| A::Error::invalid_length(i, &self))?;
                }
                Ok(FixedArray(out))
            }
        }
        d.deserialize_tuple(N, V::<T, N>(PhantomData))
    }
}

impl<T: RosFieldType, const N: usize> RosFieldType for FixedArray<T, N> {
    fn ros_type() -> String {
        format!("{}[{N}]", T::ros_type())
    }
    fn collect_dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        T::collect_dependencies(out)
    }
}
