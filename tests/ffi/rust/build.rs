// Links libfcg.so from FCG_LIBDIR, or from where pkg-config's fcg.pc says.
use std::process::Command;

fn main() {
    println!("cargo:rerun-if-env-changed=FCG_LIBDIR");
    let dir = match std::env::var("FCG_LIBDIR") {
        Ok(d) => d,
        Err(_) => {
            let out = Command::new("pkg-config")
                .args(["--variable=libdir", "fcg"])
                .output()
                .expect("FCG_LIBDIR is not set and pkg-config cannot be run");
            assert!(out.status.success(), "FCG_LIBDIR is not set and pkg-config does not know fcg");
            String::from_utf8(out.stdout).unwrap().trim().to_string()
        }
    };
    println!("cargo:rustc-link-search=native={dir}");
    println!("cargo:rustc-link-lib=dylib=fcg");
}
