//! `modelDescription.xml` (master/src/fmi/model_description.rs): any text gives a description
//! or an error, never a panic; what a parsed description answers must not panic either.
#![no_main]

use cosim::fmi::model_description::ModelDescription;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(md) = ModelDescription::parse(text, "modelDescription.xml") {
        for (i, v) in md.variables.iter().enumerate() {
            let _ = md.output_dependencies(i);
            let _ = md.variable(&v.name);
            let _ = md.unit(&v.name);
            let _ = v.effective_initial();
        }
    }
});
