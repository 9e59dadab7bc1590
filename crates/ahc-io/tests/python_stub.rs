//! The Python stubs type `config=` and `set=` with the library's config keys: this test fails
//! when the committed part of `crates/ahc-py/python/ahc/__init__.pyi` differs from what the
//! schema generates; `AHC_BLESS=1 cargo test -p ahc-io --test python_stub` rewrites it.

const BEGIN: &str = "# config-keys:begin (generated from ahc::params::SCHEMA by crates/ahc-io/tests/python_stub.rs)\n";
const END: &str = "# config-keys:end";

#[test]
fn python_stubs_name_every_config_key() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../ahc-py/python/ahc/__init__.pyi"
    );
    let stubs = std::fs::read_to_string(path).unwrap();
    let generated = ahc_io::python_stub::config_stub();
    let (head, rest) = stubs.split_once(BEGIN).expect("begin marker");
    let (current, tail) = rest.split_once(END).expect("end marker");
    if current != generated {
        if std::env::var_os("AHC_BLESS").is_some() {
            std::fs::write(path, format!("{head}{BEGIN}{generated}{END}{tail}")).unwrap();
        } else {
            panic!(
                "the config keys in __init__.pyi are stale: run AHC_BLESS=1 cargo test -p ahc-io --test python_stub"
            );
        }
    }
}
