//! What FMI 2.0 and FMI 3.0 import share before their C APIs differ: unpacking a `.fmu`
//! (only the description, this platform's binaries and the resources), choosing the
//! interface it runs with, and finding and loading its binary for this platform. A
//! [`Version`] holds what differs: the platform folder and how messages name the version.

use crate::error::{Error, Result};
use crate::fmi::model::Interface;
use crate::fmi::model_description::ModelDescription;
use crate::fmi::{platform, symbols};
use libloading::Library;
use std::path::Path;

/// What the shared steps need to know of an FMI version.
pub(crate) struct Version {
    /// "FMI 2.0", "FMI 3.0".
    name: &'static str,
    /// Whether messages about its interfaces and binaries name the version (FMI 3.0's do, so
    /// that a user who thinks of the FMU as an FMI 2.0 one sees why).
    named_in_messages: bool,
    /// The prefix of the temporary folder it is unpacked to.
    temp_prefix: &'static str,
    /// The `binaries/` folder of this platform.
    platform: &'static str,
    /// `binaries/<platform>/<id><suffix>`.
    binary_path: fn(&str) -> String,
    /// The folder an FMU of another version has for this platform, and that version: an FMU
    /// having it is told (a common mistake when a tool moves from FMI 2.0 to 3.0).
    other_folder: Option<(&'static str, &'static str)>,
}

pub(crate) const FMI2: Version = Version {
    name: "FMI 2.0",
    named_in_messages: false,
    temp_prefix: "cosim-fmu-",
    platform: platform::PLATFORM,
    binary_path: platform::binary_path,
    other_folder: None,
};

pub(crate) const FMI3: Version = Version {
    name: "FMI 3.0",
    named_in_messages: true,
    temp_prefix: "cosim-fmu3-",
    platform: platform::PLATFORM3,
    binary_path: platform::binary_path3,
    other_folder: Some((platform::PLATFORM, "FMI 2.0")),
};

impl Version {
    /// "FMI 3.0 " before an interface's name in messages, or nothing.
    fn before_interface(&self) -> String {
        if self.named_in_messages {
            format!("{} ", self.name)
        } else {
            String::new()
        }
    }
}

/// An unpacked FMU: its files, its description and the interface chosen to run it with.
pub(crate) struct Unpacked {
    pub dir: tempfile::TempDir,
    pub md: ModelDescription,
    /// The platforms the FMU has binaries for (`binaries/<platform>/` in the archive).
    pub platforms: Vec<String>,
    pub interface: Interface,
    /// The model identifier of that interface (its binary's name).
    pub model_identifier: String,
}

/// Unpack the `.fmu` at `path` (named `label` in messages) to a temporary folder, read its
/// description and choose its interface ([`choose_interface`]).
pub(crate) fn unpack(
    path: &Path,
    label: &str,
    want: Option<Interface>,
    version: &Version,
) -> Result<Unpacked> {
    if !path.exists() {
        return Err(Error::invalid(format!("{label}: no such file")));
    }
    let dir = tempfile::Builder::new()
        .prefix(version.temp_prefix)
        .tempdir()
        .map_err(|e| Error::io(std::env::temp_dir(), e))?;
    // only what is used: the description, this platform's binaries, the resources
    let this_platform = format!("binaries/{}/", version.platform);
    let used = |name: &str| {
        name == "modelDescription.xml"
            || name.starts_with(&this_platform)
            || name.starts_with("resources/")
    };
    let names = crate::archive::extract_zip(path, label, dir.path(), "an FMU", &used)?;
    let mut platforms: Vec<String> = names
        .iter()
        .filter_map(|n| n.strip_prefix("binaries/")?.split_once('/'))
        .map(|(p, _)| p.to_string())
        .filter(|p| !p.is_empty())
        .collect();
    platforms.sort();
    platforms.dedup();
    let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml")).map_err(|_| {
        Error::invalid(format!(
            "{label} is not an FMU: it has no modelDescription.xml"
        ))
    })?;
    let md = ModelDescription::parse(&xml, &format!("{label}/modelDescription.xml"))?;
    let (interface, model_identifier) = choose_interface(&md, want, label, version)?;
    Ok(Unpacked {
        dir,
        md,
        platforms,
        interface,
        model_identifier,
    })
}

/// The interface `want`ed, or (None) Co-Simulation when the FMU offers it, else Model
/// Exchange; and that interface's model identifier. Refused when the FMU lacks it.
pub(crate) fn choose_interface(
    md: &ModelDescription,
    want: Option<Interface>,
    label: &str,
    version: &Version,
) -> Result<(Interface, String)> {
    let v = version.before_interface();
    let cs = md.co_simulation.as_ref().map(|cs| &cs.model_identifier);
    let me = md.model_exchange.as_ref().map(|me| &me.model_identifier);
    let (interface, id) = match (want, cs, me) {
        (Some(Interface::ModelExchange), _, Some(me)) => (Interface::ModelExchange, me),
        (Some(Interface::ModelExchange), _, None) => {
            return Err(Error::invalid(format!(
                "{label} offers no {v}Model Exchange interface (only Co-Simulation); it cannot run as ME"
            )))
        }
        (Some(Interface::CoSimulation), None, _) => {
            return Err(Error::invalid(format!(
                "{label} offers no {v}Co-Simulation interface (only Model Exchange)"
            )))
        }
        (_, Some(cs), _) => (Interface::CoSimulation, cs),
        (None, None, Some(me)) => (Interface::ModelExchange, me),
        // the description parsers refuse a description with neither
        (None, None, None) => {
            return Err(Error::invalid(format!(
                "{label} offers neither {v}Co-Simulation nor Model Exchange"
            )))
        }
    };
    Ok((interface, id.clone()))
}

/// Load the binary of model identifier `id` for this platform from the unpacked files `dir`
/// (None once a binary took them): refused, naming the platforms the FMU has binaries for,
/// when there is none; else as [`symbols::open_library`] checks it.
pub(crate) fn open_binary(
    dir: Option<&tempfile::TempDir>,
    label: &str,
    id: &str,
    platforms: &[String],
    version: &Version,
) -> Result<Library> {
    let Some(dir) = dir.map(|d| d.path()) else {
        return Err(Error::invalid(format!("{label}: unpacked files gone")));
    };
    let binary = (version.binary_path)(id);
    let so = dir.join(&binary);
    if !so.is_file() {
        let has = if platforms.is_empty() {
            "it has no binaries".to_string()
        } else {
            format!("it has binaries for: {}", platforms.join(", "))
        };
        let hint = match version.other_folder {
            Some((folder, other)) if platforms.iter().any(|p| p == folder) => format!(
                " ({folder} is the {other} name of the folder; {} names it {})",
                version.name, version.platform
            ),
            _ => String::new(),
        };
        let named = if version.named_in_messages {
            format!(" ({})", version.name)
        } else {
            String::new()
        };
        return Err(Error::invalid(format!(
            "{label}{named} has no binary for {} ({binary}); {has}{hint}",
            version.platform
        )));
    }
    symbols::open_library(dir, &so, &binary, label, id)
}

/// Whether the description of the interface run declares providesDirectionalDerivative(s).
pub(crate) fn declares_directional_derivative(md: &ModelDescription, interface: Interface) -> bool {
    match interface {
        Interface::CoSimulation => md
            .co_simulation
            .as_ref()
            .is_some_and(|c| c.provides_directional_derivative),
        Interface::ModelExchange => md
            .model_exchange
            .as_ref()
            .is_some_and(|m| m.provides_directional_derivative),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A description offering the interfaces given (model identifiers "Cs", "Me").
    fn md(cs: bool, me: bool) -> ModelDescription {
        let cs = if cs {
            r#"<CoSimulation modelIdentifier="Cs"/>"#
        } else {
            ""
        };
        let me = if me {
            r#"<ModelExchange modelIdentifier="Me"/>"#
        } else {
            ""
        };
        let xml = format!(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g">{cs}{me}<ModelVariables/><ModelStructure/></fmiModelDescription>"#
        );
        ModelDescription::parse(&xml, "m.xml").expect("a valid description")
    }

    fn chosen(md: &ModelDescription, want: Option<Interface>, v: &Version) -> String {
        match choose_interface(md, want, "m.fmu", v) {
            Ok((i, id)) => format!("{i:?} {id}"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn co_simulation_is_preferred_and_a_missing_interface_is_named() {
        let both = md(true, true);
        assert_eq!(chosen(&both, None, &FMI2), "CoSimulation Cs");
        assert_eq!(
            chosen(&both, Some(Interface::ModelExchange), &FMI2),
            "ModelExchange Me"
        );
        let me_only = md(false, true);
        assert_eq!(chosen(&me_only, None, &FMI2), "ModelExchange Me");
        let e = chosen(&me_only, Some(Interface::CoSimulation), &FMI3);
        assert!(
            e.contains("m.fmu offers no FMI 3.0 Co-Simulation interface (only Model Exchange)"),
            "{e}"
        );
        let cs_only = md(true, false);
        let e = chosen(&cs_only, Some(Interface::ModelExchange), &FMI2);
        assert!(
            e.contains(
                "m.fmu offers no Model Exchange interface (only Co-Simulation); it cannot run as ME"
            ),
            "{e}"
        );
    }

    #[test]
    fn a_missing_binary_names_the_folders_there_are() {
        let dir = tempfile::tempdir().unwrap();
        let platforms = vec![platform::PLATFORM.to_string()];
        let e = open_binary(Some(&dir), "m.fmu", "M", &platforms, &FMI3)
            .expect_err("no binary")
            .to_string();
        let want = format!(
            "m.fmu (FMI 3.0) has no binary for {p3} ({}); it has binaries for: {p2} ({p2} is the FMI 2.0 name of the folder; FMI 3.0 names it {p3})",
            platform::binary_path3("M"),
            p2 = platform::PLATFORM,
            p3 = platform::PLATFORM3
        );
        assert!(e.contains(&want), "{e}");
        let e = open_binary(Some(&dir), "m.fmu", "M", &[], &FMI2)
            .expect_err("no binary")
            .to_string();
        let want = format!(
            "m.fmu has no binary for {} ({}); it has no binaries",
            platform::PLATFORM,
            platform::binary_path("M")
        );
        assert!(e.contains(&want), "{e}");
        assert!(e.ends_with("it has no binaries"), "{e}");
    }
}
