//! Gives the C library an ELF SONAME, `libwheeltrack.so.<major>`, so that a
//! program linked against the installed `libwheeltrack.so` (a symlink, see
//! scripts/install-c.sh) records the versioned name and keeps working when a
//! newer compatible library is installed. The same cdylib is the FMU's
//! `WheelTrack.so`; importers load that by path, so the SONAME there is inert.

fn main() {
    let major = std::env::var("CARGO_PKG_VERSION_MAJOR").expect("cargo sets CARGO_PKG_VERSION_MAJOR");
    if std::env::var("CARGO_CFG_TARGET_OS").is_ok_and(|os| os != "macos" && os != "windows") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libwheeltrack.so.{major}");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
