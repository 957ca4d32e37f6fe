//! What the models' integration tests share.

/// The path of the configuration `name`'s URDF in the repository. The folder is the one cargo
/// gives the running test, not the one it was compiled in: a build directory shared by checkouts
/// at different paths (as `.ci/run`'s is) keeps one test binary for all.
pub fn urdf_path(name: &str) -> String {
    let dir = std::env::var("CARGO_MANIFEST_DIR").expect("cargo test sets CARGO_MANIFEST_DIR");
    format!("{dir}/../urdf/{name}.urdf")
}
