//! What the tests of the paper's examples share: comparing matrices entry by
//! entry and the matrices the paper prints (Tsai & Lee 1988), so that the
//! tests on built mechanisms (`coupling_paper.rs`) and on the example files
//! (`examples_paper.rs`) check the same numbers.
#![allow(dead_code)]

/// Equal to 1e-12, relative to the larger magnitude (absolute near 0).
pub fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

/// Asserts `m` has the shape of `expected` and each entry is [`close`].
#[track_caller]
pub fn assert_matrix(m: &nalgebra::DMatrix<f64>, expected: &[&[f64]]) {
    assert_eq!(m.nrows(), expected.len(), "rows of {m}");
    for (i, row) in expected.iter().enumerate() {
        assert_eq!(m.ncols(), row.len(), "columns of {m}");
        for (j, &v) in row.iter().enumerate() {
            assert!(
                close(m[(i, j)], v),
                "entry ({i},{j}) = {} expected {v} in {m}",
                m[(i, j)]
            );
        }
    }
}

/// Eq. 32: the structure matrix B of Example 3 (the six-joint wrist), in
/// rotation form, whatever the radii.
pub const EQ32_B: &[&[f64]] = &[
    &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    &[1.0, 1.0, 0.0, 0.0, 0.0, 0.0],
    &[1.0, 1.0, 1.0, 0.0, 0.0, 0.0],
    &[1.0, 1.0, 1.0, 1.0, 0.0, 0.0],
    &[1.0, 1.0, 1.0, -1.0, -1.0, 0.0],
    &[1.0, 1.0, -1.0, -1.0, -1.0, 1.0],
];
