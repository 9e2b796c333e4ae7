//! The numbers and matrices of the analysis document, as it has always
//! written them: `−0` as `0`, a non-finite number as `null`, matrices as
//! arrays of rows (or, for bases, of columns).

use nalgebra::DMatrix;
use serde::ser::{Serialize, Serializer};

/// A number of the document.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl Num {
    /// The value written: `None` (null) when not finite, `−0` as `0`.
    pub fn get(self) -> Option<f64> {
        let x = self.0;
        if !x.is_finite() {
            None
        } else if x == 0.0 {
            Some(0.0)
        } else {
            Some(x)
        }
    }

    /// The text the JSON document writes for it (`serde_json`'s shortest
    /// round-trip form, `1.0`, `2.5e-7`); `None` for null.
    pub fn json(self) -> Option<String> {
        self.get()
            .and_then(serde_json::Number::from_f64)
            .map(|n| n.to_string())
    }

    /// Whether it is written as `0.0`.
    pub fn is_zero(self) -> bool {
        self.get() == Some(0.0)
    }
}

impl Serialize for Num {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.get() {
            Some(x) => s.serialize_f64(x),
            None => s.serialize_unit(),
        }
    }
}

/// Numbers of the document.
pub fn nums(v: &[f64]) -> Vec<Num> {
    v.iter().map(|&x| Num(x)).collect()
}

/// A matrix as the document writes it: a list of lists of numbers (rows,
/// or columns for a basis).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
#[serde(transparent)]
pub struct Matrix(pub Vec<Vec<Num>>);

impl Matrix {
    /// The rows of `m`.
    pub fn rows(m: &DMatrix<f64>) -> Matrix {
        Matrix(
            m.row_iter()
                .map(|r| r.iter().map(|&x| Num(x)).collect())
                .collect(),
        )
    }

    /// The columns of `m` (a basis, one vector per column).
    pub fn columns(m: &DMatrix<f64>) -> Matrix {
        Matrix(
            m.column_iter()
                .map(|c| c.iter().map(|&x| Num(x)).collect())
                .collect(),
        )
    }

    /// Rows made of these columns; a short column reads as null below its end.
    pub fn transposed(&self) -> Vec<Vec<Option<Num>>> {
        let n = self.0.iter().map(Vec::len).max().unwrap_or(0);
        (0..n)
            .map(|i| self.0.iter().map(|c| c.get(i).copied()).collect())
            .collect()
    }

    /// Number of lists (rows, or columns of a basis).
    pub fn len(&self) -> usize {
        self.0.len()
    }

    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_as_the_document_writes_them() {
        let v = serde_json::to_string(&nums(&[-0.0, 1.0, 2.5e-7, f64::NAN])).unwrap();
        assert_eq!(v, "[0.0,1.0,2.5e-7,null]");
        // As serde_json::Number displays it (the text and HTML reports always did).
        assert_eq!(Num(1e20).json().as_deref(), Some("1e+20"));
        assert_eq!(Num(f64::INFINITY).json(), None);
        let m = DMatrix::from_row_slice(2, 3, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(
            serde_json::to_string(&Matrix::rows(&m)).unwrap(),
            "[[1.0,2.0,3.0],[4.0,5.0,6.0]]"
        );
        assert_eq!(
            serde_json::to_string(&Matrix::columns(&m)).unwrap(),
            "[[1.0,4.0],[2.0,5.0],[3.0,6.0]]"
        );
    }
}
