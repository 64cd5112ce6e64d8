//! A check of an ELF shared library before `dlopen` maps it: the header is an ELF header for
//! this machine, and the file is as long as its program headers, segments and section headers
//! say. A truncated binary would otherwise be mapped past its end, and the loader's first
//! touch of the missing pages kills the process with SIGBUS.

use std::path::Path;

/// Check the ELF file `path`, shown as `shown` in the message. `Err` is the reason, one line.
pub fn check(path: &Path, shown: &str) -> Result<(), String> {
    let data = std::fs::read(path).map_err(|e| format!("{shown}: {e}"))?;
    check_bytes(&data).map_err(|why| format!("{shown} {why}; refusing to load it"))
}

fn u16_at(d: &[u8], at: usize, le: bool) -> Option<u64> {
    let b: [u8; 2] = d.get(at..at + 2)?.try_into().ok()?;
    Some(if le {
        u16::from_le_bytes(b)
    } else {
        u16::from_be_bytes(b)
    } as u64)
}

fn u32_at(d: &[u8], at: usize, le: bool) -> Option<u64> {
    let b: [u8; 4] = d.get(at..at + 4)?.try_into().ok()?;
    Some(if le {
        u32::from_le_bytes(b)
    } else {
        u32::from_be_bytes(b)
    } as u64)
}

fn u64_at(d: &[u8], at: usize, le: bool) -> Option<u64> {
    let b: [u8; 8] = d.get(at..at + 8)?.try_into().ok()?;
    Some(if le {
        u64::from_le_bytes(b)
    } else {
        u64::from_be_bytes(b)
    })
}

/// The ELF machine (`e_machine`) of this build, where known.
fn this_machine() -> Option<(u64, &'static str)> {
    if cfg!(target_arch = "x86_64") {
        Some((62, "x86-64"))
    } else if cfg!(target_arch = "aarch64") {
        Some((183, "AArch64"))
    } else if cfg!(target_arch = "x86") {
        Some((3, "x86"))
    } else if cfg!(target_arch = "arm") {
        Some((40, "ARM"))
    } else if cfg!(target_arch = "riscv64") {
        Some((243, "RISC-V"))
    } else {
        None
    }
}

/// Why `d` is not a loadable ELF shared library for this machine (the text follows the file
/// name), or `Ok`.
pub fn check_bytes(d: &[u8]) -> Result<(), String> {
    let len = d.len() as u64;
    if d.len() < 16 || &d[..4] != b"\x7fELF" {
        return Err(if d.len() < 4 {
            format!("is not an ELF shared library (it has only {len} bytes)")
        } else {
            "is not an ELF shared library (no ELF header)".to_string()
        });
    }
    let wide = match d[4] {
        1 => false,
        2 => true,
        c => return Err(format!("has an invalid ELF class ({c})")),
    };
    let native_wide = cfg!(target_pointer_width = "64");
    if wide != native_wide {
        return Err(format!(
            "is a {}-bit ELF library; this cosim is {}-bit",
            if wide { 64 } else { 32 },
            if native_wide { 64 } else { 32 }
        ));
    }
    let le = match d[5] {
        1 => true,
        2 => false,
        e => return Err(format!("has an invalid ELF data encoding ({e})")),
    };
    if le != cfg!(target_endian = "little") {
        return Err("has the other byte order than this machine".to_string());
    }
    let header_len: u64 = if wide { 64 } else { 52 };
    let truncated = |what: &str, end: u64| {
        format!("is truncated: its {what} end at byte {end}, the file has {len} bytes")
    };
    if len < header_len {
        return Err(format!(
            "is truncated: it has {len} bytes, less than an ELF header ({header_len})"
        ));
    }
    let field = |at32: usize, at64: usize| -> u64 {
        if wide {
            u64_at(d, at64, le).unwrap_or(0)
        } else {
            u32_at(d, at32, le).unwrap_or(0)
        }
    };
    let e_type = u16_at(d, 16, le).unwrap_or(0);
    if e_type != 3 {
        return Err(format!(
            "is not a shared library (ELF type {e_type}; a shared object is 3)"
        ));
    }
    let machine = u16_at(d, 18, le).unwrap_or(0);
    if let Some((m, name)) = this_machine() {
        if machine != m {
            return Err(format!(
                "is built for another machine (ELF machine {machine}; this one is {name}, {m})"
            ));
        }
    }
    let (phoff, shoff) = (field(28, 32), field(32, 40));
    // e_ehsize, then e_phentsize, e_phnum, e_shentsize, e_shnum
    let off16: usize = if wide { 52 } else { 40 };
    let phentsize = u16_at(d, off16 + 2, le).unwrap_or(0);
    let phnum = u16_at(d, off16 + 4, le).unwrap_or(0);
    let shentsize = u16_at(d, off16 + 6, le).unwrap_or(0);
    let shnum = u16_at(d, off16 + 8, le).unwrap_or(0);
    let end = |off: u64, n: u64, size: u64| off.checked_add(n.checked_mul(size)?);
    let ph_end = end(phoff, phnum, phentsize).unwrap_or(u64::MAX);
    if phnum > 0 && ph_end > len {
        return Err(truncated("program headers", ph_end));
    }
    // every segment's bytes in the file
    for i in 0..phnum {
        let at = (phoff + i * phentsize) as usize;
        let (offset, filesz) = if wide {
            (u64_at(d, at + 8, le), u64_at(d, at + 32, le))
        } else {
            (u32_at(d, at + 4, le), u32_at(d, at + 16, le))
        };
        let seg_end = offset
            .zip(filesz)
            .and_then(|(o, s)| o.checked_add(s))
            .unwrap_or(u64::MAX);
        if seg_end > len {
            return Err(truncated(&format!("segment {i}'s bytes"), seg_end));
        }
    }
    let sh_end = end(shoff, shnum, shentsize).unwrap_or(u64::MAX);
    if shnum > 0 && sh_end > len {
        return Err(truncated("section headers", sh_end));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// This test binary itself is a loadable ELF for this machine (when it is a PIE, a
    /// shared object by type); a cut copy of it is truncated.
    #[test]
    #[cfg(all(target_os = "linux", target_pointer_width = "64"))]
    fn a_cut_library_is_truncated() {
        let exe = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        if u16_at(&exe, 16, true) == Some(3) {
            assert_eq!(check_bytes(&exe), Ok(()));
        }
        let mut cut = exe[..4096].to_vec();
        cut[16] = 3; // as a shared object
        cut[17] = 0;
        let why = check_bytes(&cut).unwrap_err();
        assert!(why.starts_with("is truncated:"), "{why}");
        assert!(check_bytes(b"#!/bin/sh\n")
            .unwrap_err()
            .contains("no ELF header"));
        assert!(check_bytes(b"").unwrap_err().contains("only 0 bytes"));
    }
}
