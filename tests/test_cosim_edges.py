"""Reliability edges of `cosim` (issue "Reliability", items 2 and 7), run the way a user hits
them: zip bombs and unused archive entries, an output that is an input, a closed pipe and a
full disk, a truncated binary, a directory or a device as a source, a dotted instance name,
SSP namespaces and connectors, and an output into a missing directory. Each ends in one
`error:` line (or a `warning:`), never a panic, a signal or a lost input.
"""

from __future__ import annotations

import pathlib
import shutil
import subprocess
import zipfile

import pytest

from conftest import QC, fmu_path
from cosim_helpers import (
    Comp, Conn, NAMESPACES, assert_clean_error, assert_no_panic, check_ok, cosim_env, cosim_path, describe,
    lab_system, make_ssp, make_system_dir, repack_fmu, run_cosim, ssd_xml, ssv_xml, stderr_lines, write_zip,
)
from hostile_fmus import build_hostile_fmu

RUN = ["--stop-time", "0.01", "--step-size", "0.001"]


def q_comp(name="q", connectors=None, fmu=None, **kw):
    return Comp(name, fmu or fmu_path(QC), connectors if connectors is not None else
                [("zr", "input", "Real"), ("zs", "output", "Real")], **kw)


def two_cars(tmp_path, name="s.ssp", conns=None, comps=None, validate=True):
    """A system of two quarter cars, one driving the other's road input."""
    comps = comps or [q_comp("a"), q_comp("b")]
    conns = conns if conns is not None else [Conn("a", "zs", "b", "zr")]
    return make_ssp(tmp_path / name, comps, conns, validate=validate)


# ------------------------------------------------------------------ zip bombs

def bomb(tmp_path, where: str, size: int) -> pathlib.Path:
    """The QuarterCar FMU plus `size` bytes of zeros at `where`, deflated (about 1000:1)."""
    dest = tmp_path / f"bomb-{where.replace('/', '_')}.fmu"
    with zipfile.ZipFile(fmu_path(QC)) as zin, zipfile.ZipFile(dest, "w", zipfile.ZIP_DEFLATED) as zout:
        for info in zin.infolist():
            zout.writestr(info.filename, zin.read(info.filename))
        info = zipfile.ZipInfo(where)
        info.compress_type = zipfile.ZIP_DEFLATED
        with zout.open(info, "w", force_zip64=True) as f:
            block = bytes(1 << 20)
            for _ in range(size >> 20):
                f.write(block)
    return dest


def test_a_zip_bomb_is_refused_before_it_is_unpacked(cosim, tmp_path):
    fmu = bomb(tmp_path, "resources/zeros.bin", 64 << 20)
    assert fmu.stat().st_size < 1 << 20
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    env = {"TMPDIR": str(tmp)}
    out = tmp_path / "o.csv"
    # the default ratio limit (200) stops it
    proc = run_cosim(["simulate", fmu, *RUN, "--output-file", out], cwd=tmp_path, env_extra=env)
    assert_clean_error(proc, str(fmu), "resources/zeros.bin", "compression ratio", "limit of 200",
                       "--max-compression-ratio")
    # past the ratio, the size limit
    proc = run_cosim(["simulate", fmu, *RUN, "--max-compression-ratio", "10000", "--max-unpacked-size", "16M",
                      "--output-file", out], cwd=tmp_path, env_extra=env)
    assert_clean_error(proc, "resources/zeros.bin", "16 MiB", "--max-unpacked-size")
    # nothing left behind, nothing written
    assert list(tmp.iterdir()) == []
    assert not out.exists()
    # inside an .ssp the same limits hold for the archive and for the FMU in it
    ssp = make_ssp(tmp_path / "bomb.ssp", [q_comp(fmu=fmu, source="resources/QuarterCar.fmu")],
                   extra={"resources/QuarterCar.fmu": fmu})
    proc = run_cosim(["run", ssp, *RUN, "-o", out], cwd=tmp_path, env_extra=env)
    assert_clean_error(proc, "resources/zeros.bin", "--max-compression-ratio")
    proc = run_cosim(["info", ssp, "--max-unpacked-size", "1M"], cwd=tmp_path, env_extra=env)
    assert_clean_error(proc, "resources/QuarterCar.fmu", "resources/zeros.bin", "1 MiB", "--max-unpacked-size")
    # the archive itself is limited too
    proc = run_cosim(["info", ssp, "--max-unpacked-size", "100K"], cwd=tmp_path, env_extra=env)
    assert_clean_error(proc, "bomb.ssp", "resources/QuarterCar.fmu", "100 KiB", "--max-unpacked-size")
    assert list(tmp.iterdir()) == []
    # raised, it runs
    proc = run_cosim(["simulate", fmu, *RUN, "--max-compression-ratio", "10000", "--max-unpacked-size", "1G",
                      "--output-file", out], cwd=tmp_path, env_extra=env)
    check_ok(proc)
    assert list(tmp.iterdir()) == []
    # an isolated FMU's server unpacks it under the same limits: refused, then raised
    proc = run_cosim(["simulate", fmu, *RUN, "--isolate", "--max-compression-ratio", "10000",
                      "--max-unpacked-size", "16M", "--output-file", out], cwd=tmp_path, env_extra=env)
    assert_clean_error(proc, "resources/zeros.bin", "16 MiB", "--max-unpacked-size")
    check_ok(run_cosim(["simulate", fmu, *RUN, "--isolate", "--max-compression-ratio", "10000",
                        "--max-unpacked-size", "1G", "--output-file", out], cwd=tmp_path, env_extra=env))


def test_a_bomb_as_model_description_is_refused_by_info(cosim, tmp_path):
    def inflate(xml: bytes) -> bytes:
        return xml + b"\n<!--" + b" " * (8 << 20) + b"-->\n"
    fmu = repack_fmu(fmu_path(QC), tmp_path / "Big.fmu", replace={"modelDescription.xml": inflate})
    proc = run_cosim(["info", fmu], cwd=tmp_path)
    assert_clean_error(proc, "modelDescription.xml", "compression ratio", "--max-compression-ratio")
    check_ok(run_cosim(["info", fmu, "--max-compression-ratio", "100000"], cwd=tmp_path))


def test_unused_entries_are_not_unpacked(cosim, tmp_path):
    # 64 MiB of zeros in documentation/ (and a binary for another platform): never extracted,
    # so neither limit applies
    fmu = bomb(tmp_path, "documentation/zeros.bin", 64 << 20)
    proc = run_cosim(["simulate", fmu, *RUN, "--max-unpacked-size", "16M", "--output-file", tmp_path / "o.csv"],
                     cwd=tmp_path)
    check_ok(proc)
    assert stderr_lines(proc) == [], describe(proc)


def test_the_limits_are_flags_with_stated_defaults(cosim):
    for command in ("run", "simulate", "info"):
        proc = run_cosim([command, "--help"])
        check_ok(proc)
        text = " ".join(proc.stdout.split())
        assert "--max-unpacked-size" in text and "1G" in text, text
        assert "--max-compression-ratio" in text and "200" in text, text
    proc = run_cosim(["info", fmu_path(QC), "--max-unpacked-size", "lots"])
    assert_no_panic(proc)
    assert proc.returncode != 0 and "lots" in proc.stderr, describe(proc)


# ------------------------------------------------------------------ the output is an input

def test_the_output_cannot_be_an_input(cosim, tmp_path):
    fmu = tmp_path / "QC.fmu"
    shutil.copy(fmu_path(QC), fmu)
    before = fmu.read_bytes()
    proc = run_cosim(["simulate", fmu, *RUN, "--output-file", fmu], cwd=tmp_path)
    assert_clean_error(proc, "QC.fmu", "is an input")
    # the same file by another name
    proc = run_cosim(["simulate", fmu, *RUN, "--output-file", tmp_path / "." / "QC.fmu"], cwd=tmp_path)
    assert_clean_error(proc, "is an input")
    inputs = tmp_path / "in.csv"
    inputs.write_text("time,zr\n0,0\n1,0\n")
    proc = run_cosim(["simulate", fmu, *RUN, "--input-file", inputs, "--output-file", inputs], cwd=tmp_path)
    assert_clean_error(proc, "in.csv", "is an input")
    assert fmu.read_bytes() == before
    assert inputs.read_text() == "time,zr\n0,0\n1,0\n"

    ssp = two_cars(tmp_path)
    before = ssp.read_bytes()
    proc = run_cosim(["run", ssp, *RUN, "-o", ssp], cwd=tmp_path)
    assert_clean_error(proc, "s.ssp", "is an input")
    assert ssp.read_bytes() == before

    # a directory system: its SSD, an FMU in it, an .ssv it binds
    d = tmp_path / "sys"
    ssd = make_system_dir(d, [q_comp(ssv="params.ssv")])
    (d / "params.ssv").write_text(ssv_xml({"ms": 250.0}))
    saved = {p: p.read_bytes() for p in (ssd, d / "resources" / "QuarterCar.fmu", d / "params.ssv")}
    for target in saved:
        for system in (d, ssd):
            proc = run_cosim(["run", system, *RUN, "-o", target], cwd=tmp_path)
            assert_clean_error(proc, target.name, "is an input")
    assert all(p.read_bytes() == b for p, b in saved.items())
    check_ok(run_cosim(["run", d, *RUN, "-o", d / "out.csv"], cwd=tmp_path))


# ------------------------------------------------------------------ stdout closed or full

def test_a_closed_pipe_ends_quietly(cosim):
    cmd = f"'{cosim_path()}' info '{lab_system('exp7_braking_oval')}' | head -c 10 > /dev/null"
    proc = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True, env=cosim_env(),
                          timeout=60)
    assert proc.stderr.strip() == "", proc.stderr
    assert proc.returncode == 0, proc.returncode
    # `| true` closes the pipe before cosim writes at all
    cmd = f"'{cosim_path()}' info '{fmu_path(QC)}' | true"
    proc = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True, env=cosim_env(),
                          timeout=60)
    assert proc.stderr.strip() == "" and proc.returncode == 0, (proc.returncode, proc.stderr)


def test_a_full_disk_is_one_error_line(cosim, tmp_path):
    with open("/dev/full", "w") as full:
        proc = subprocess.run([str(cosim_path()), "info", lab_system("exp7_braking_oval")], stdout=full,
                              stderr=subprocess.PIPE, text=True, env=cosim_env(), timeout=60)
    assert proc.returncode == 1, proc.returncode
    lines = [x for x in proc.stderr.splitlines() if x.strip()]
    assert len(lines) == 1 and lines[0].startswith("error:") and "No space left" in lines[0], proc.stderr
    proc = run_cosim(["simulate", fmu_path(QC), *RUN, "--output-file", "/dev/full"], cwd=tmp_path)
    assert_clean_error(proc, "/dev/full", "No space left")


# ------------------------------------------------------------------ binaries

def test_a_truncated_binary_is_an_error(cosim, tmp_path):
    fmu = repack_fmu(fmu_path(QC), tmp_path / "Cut.fmu",
                     replace={"binaries/linux64/QuarterCar.so": lambda data: data[:4096]})
    proc = run_cosim(["simulate", fmu, *RUN, "--output-file", tmp_path / "o.csv"], cwd=tmp_path)
    assert_clean_error(proc, "QuarterCar.so", "truncated")
    # info reads only the description: the cut binary does not matter there
    check_ok(run_cosim(["info", fmu], cwd=tmp_path))


def test_a_null_version_string_is_an_error(cosim, tmp_path):
    fmu = build_hostile_fmu(tmp_path, "NullVersion", null_version=True)
    proc = run_cosim(["simulate", fmu, *RUN, "--output-file", tmp_path / "o.csv"], cwd=tmp_path)
    assert_clean_error(proc, "fmi2GetVersion returned NULL")


# ------------------------------------------------------------------ sources that are not files

def test_a_source_that_is_a_directory_or_a_device_says_so(cosim, tmp_path):
    (tmp_path / "dir.fmu").mkdir()
    proc = run_cosim(["simulate", tmp_path / "dir.fmu", *RUN], cwd=tmp_path)
    assert_clean_error(proc, "dir.fmu", "is a directory")
    proc = run_cosim(["simulate", "/dev/null", *RUN], cwd=tmp_path)
    assert_clean_error(proc, "/dev/null", "not a regular file", "character device")
    proc = run_cosim(["info", "/dev/null"], cwd=tmp_path)
    assert_clean_error(proc, "/dev/null", "character device")
    # a component whose source is a directory or a device
    d = tmp_path / "sys"
    ssd = make_system_dir(d, [q_comp()])
    (d / "resources" / "QuarterCar.fmu").unlink()
    (d / "resources" / "QuarterCar.fmu").mkdir()
    proc = run_cosim(["run", ssd, *RUN, "-o", tmp_path / "o.csv"], cwd=tmp_path)
    msg = assert_clean_error(proc, "resources/QuarterCar.fmu", "is a directory")
    assert "not found" not in msg, msg
    ssd.write_text(ssd_xml("sys", [q_comp(source="/dev/null")]))
    proc = run_cosim(["run", ssd, *RUN, "-o", tmp_path / "o.csv"], cwd=tmp_path)
    msg = assert_clean_error(proc, "/dev/null", "character device")
    assert "not found" not in msg, msg
    # a parameter binding source that is a directory
    (d / "resources" / "QuarterCar.fmu").rmdir()
    shutil.copy(fmu_path(QC), d / "resources" / "QuarterCar.fmu")
    (d / "p.ssv").mkdir()
    ssd.write_text(ssd_xml("sys", [q_comp(ssv="p.ssv")]))
    proc = run_cosim(["run", ssd, *RUN, "-o", tmp_path / "o.csv"], cwd=tmp_path)
    msg = assert_clean_error(proc, "p.ssv", "is a directory")
    assert "not found" not in msg, msg


# ------------------------------------------------------------------ names

def test_an_instance_name_with_a_dot_is_refused(cosim, tmp_path):
    ssp = make_ssp(tmp_path / "dot.ssp", [q_comp("front.car")])
    proc = run_cosim(["run", ssp, *RUN, "-o", tmp_path / "o.csv"], cwd=tmp_path)
    assert_clean_error(proc, "front.car", "\".\"")
    proc = run_cosim(["info", ssp], cwd=tmp_path)
    assert_clean_error(proc, "front.car", "\".\"")


# ------------------------------------------------------------------ SSP namespaces and connectors

def test_ssp_namespaces_are_checked(cosim, tmp_path):
    good = ssd_xml("s", [q_comp("a"), q_comp("b")], [Conn("a", "zs", "b", "zr")])
    members = {"resources/QuarterCar.fmu": fmu_path(QC)}
    # a wrong namespace: not an SSP 1.0 document
    wrong = good.replace("http://ssp-standard.org/SSP1/SystemStructureDescription", "http://example.com/ssd")
    ssp = write_zip(tmp_path / "wrong.ssp", {"SystemStructure.ssd": wrong, **members})
    assert_clean_error(run_cosim(["run", ssp, *RUN, "-o", tmp_path / "o.csv"], cwd=tmp_path),
                       "http://example.com/ssd", "http://ssp-standard.org/SSP1/SystemStructureDescription")
    # none at all: a warning, and it runs
    bare = good.replace(NAMESPACES, "").replace("ssd:", "").replace("ssc:", "").replace("ssv:", "")
    ssp = write_zip(tmp_path / "bare.ssp", {"SystemStructure.ssd": bare, **members})
    proc = check_ok(run_cosim(["run", ssp, *RUN, "-o", tmp_path / "o.csv"], cwd=tmp_path))
    warnings = [x for x in stderr_lines(proc) if x.startswith("warning:")]
    assert len(warnings) == 1 and "namespace" in warnings[0], describe(proc)
    # a wrong namespace in an .ssv
    ssv = ssv_xml({"ms": 250.0}).replace("http://ssp-standard.org/SSP1/SystemStructureParameterValues",
                                         "http://example.com/ssv")
    ssp = make_ssp(tmp_path / "ssv.ssp", [q_comp(ssv="resources/p.ssv")], extra={"resources/p.ssv": ssv},
                   validate=False)
    assert_clean_error(run_cosim(["run", ssp, *RUN, "-o", tmp_path / "o.csv"], cwd=tmp_path),
                       "p.ssv", "http://example.com/ssv")


def test_connections_to_undeclared_connectors_warn(cosim, tmp_path):
    # b declares no connectors; the FMU has zr: legal in practice (OMSimulator, fmpy), a warning
    ssp = two_cars(tmp_path, comps=[q_comp("a"), q_comp("b", connectors=[])])
    proc = check_ok(run_cosim(["run", ssp, *RUN, "-o", tmp_path / "o.csv"], cwd=tmp_path))
    lines = stderr_lines(proc)
    assert len(lines) == 1 and lines[0].startswith("warning:") and "b.zr" in lines[0] \
        and "not declare" in lines[0], describe(proc)
    # the FMU lacks the variable too: refused
    ssp = two_cars(tmp_path, name="t.ssp", conns=[Conn("a", "zs", "b", "nope")],
                   comps=[q_comp("a"), q_comp("b", connectors=[])])
    assert_clean_error(run_cosim(["run", ssp, *RUN, "-o", tmp_path / "o.csv"], cwd=tmp_path), "nope")


def test_a_connector_kind_must_agree_with_the_causality(cosim, tmp_path):
    # zs is an output of the FMU; declared an input: refused
    ssp = two_cars(tmp_path, comps=[q_comp("a", [("zs", "input", "Real")]), q_comp("b")])
    assert_clean_error(run_cosim(["run", ssp, *RUN, "-o", tmp_path / "o.csv"], cwd=tmp_path),
                       "a.zs", "input", "output")
    # ms is a parameter; declared an input: a warning (it is still set as a start value)
    ssp = two_cars(tmp_path, name="t.ssp", comps=[q_comp("a", [("zs", "output", "Real"), ("ms", "input", "Real")]),
                                                  q_comp("b")])
    proc = check_ok(run_cosim(["run", ssp, *RUN, "-o", tmp_path / "o.csv"], cwd=tmp_path))
    lines = stderr_lines(proc)
    assert len(lines) == 1 and lines[0].startswith("warning:") and "a.ms" in lines[0], describe(proc)


def test_the_lab_systems_load_without_warnings(cosim):
    for ssp in sorted(pathlib.Path(lab_system("exp3_quarter_car")).parent.glob("*.ssp")):
        proc = check_ok(run_cosim(["info", ssp]))
        assert stderr_lines(proc) == [], describe(proc)


# ------------------------------------------------------------------ output directories

def test_output_into_a_missing_directory_is_refused(cosim, tmp_path):
    proc = run_cosim(["simulate", fmu_path(QC), *RUN, "--output-file", tmp_path / "no" / "such" / "o.csv"],
                     cwd=tmp_path)
    assert_clean_error(proc, "no/such", "does not exist")
    proc = run_cosim(["run", two_cars(tmp_path), *RUN, "-o", tmp_path / "no" / "o.csv"], cwd=tmp_path)
    assert_clean_error(proc, "does not exist")
    (tmp_path / "o.csv").write_text("time,x\n0,1\n1,2\n")
    proc = run_cosim(["plot", tmp_path / "o.csv", "-o", tmp_path / "no" / "o.png"], cwd=tmp_path)
    assert_clean_error(proc, "does not exist")
    assert not (tmp_path / "no").exists()
    # an existing directory is fine, a relative file name too
    check_ok(run_cosim(["simulate", fmu_path(QC), *RUN, "--output-file", "o2.csv"], cwd=tmp_path))
    assert (tmp_path / "o2.csv").is_file()
