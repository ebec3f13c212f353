"""The ctypes layer is the generated one: every prototype of
trifocal/_generated.py (which bindings/abi.py writes from the header) is
bound to an exported function with the mapped argtypes and restype, and
the library's own tables (options, status families) agree with the
generated constants."""

from __future__ import annotations

import ctypes
import os
import re
import shutil
import subprocess
import sys

import pytest

import trifocal
from trifocal import _capi as cap
from trifocal import _generated as gen
from conftest import BINDINGS

ABI_PY = os.path.join(BINDINGS, "abi.py")


def generated_constants(prefix=""):
    return {k: v for k, v in vars(gen).items()
            if re.fullmatch(r"TFT_[A-Z0-9_]+", k) and k.startswith(prefix)}


# ---- prototypes ----------------------------------------------------------------

def test_every_generated_prototype_is_bound():
    assert len(gen.PROTOTYPES) > 50
    assert cap.FUNCTIONS == tuple(gen.PROTOTYPES)
    for name, (ret, params) in gen.PROTOTYPES.items():
        f = getattr(cap, name)
        assert isinstance(f, ctypes._CFuncPtr), name
        assert f.restype is cap.ctype(ret), name
        assert f.argtypes == [cap.ctype(p) for p in params], name
        assert getattr(cap.lib, name)       # exported by the library


def test_every_exported_function_has_a_prototype():
    """The other direction: nothing the library exports is left unbound
    (nm -D lists its dynamic symbols)."""
    path = os.path.realpath(trifocal.library_path)
    if shutil.which("nm") is None or not os.path.isfile(path):
        pytest.skip("no nm, or the library was loaded by name")
    out = subprocess.run(["nm", "-D", "--defined-only", path],
                         capture_output=True, text=True, check=True).stdout
    exported = {line.split()[2].split("@")[0] for line in out.splitlines()
                if len(line.split()) == 3 and line.split()[1] == "T"}
    assert exported == set(gen.PROTOTYPES)


def test_type_mapping():
    assert cap.ctype("int") is ctypes.c_int
    assert cap.ctype("uint64_t") is ctypes.c_uint64
    assert cap.ctype("size_t") is ctypes.c_size_t
    assert cap.ctype("void") is None
    assert cap.ctype("const char *") is ctypes.c_char_p
    for ptr in ("double *", "const double *", "unsigned char *",
                "tft_problem * *", "const size_t *", "const char * *"):
        assert cap.ctype(ptr) is ctypes.c_void_p
    with pytest.raises(TypeError, match="no ctypes mapping"):
        cap.ctype("long")
    spellings = {t for ret, params in gen.PROTOTYPES.values()
                 for t in [ret] + params}
    for t in spellings:                     # every spelling maps
        cap.ctype(t)


def test_status_functions_raise_and_value_functions_do_not():
    assert cap.VALUE_FUNCTIONS <= set(gen.PROTOTYPES)
    for name in cap.VALUE_FUNCTIONS:
        assert gen.PROTOTYPES[name][0] == "int"
    for name in cap.FUNCTIONS:
        f = getattr(cap, name)
        if cap.is_status(name):
            want = (cap._check_handle if cap.takes_handle(name)
                    else cap._check_plain)
            assert f.errcheck is want, name
            assert getattr(cap.unchecked, name).errcheck is None, name
        else:
            assert getattr(f, "errcheck", None) is None, name
            assert not hasattr(cap.unchecked, name)


def test_generated_file_is_current():
    """bindings/abi.py check: _generated.py is what the header gives."""
    if not os.path.isfile(ABI_PY):
        pytest.skip("bindings/abi.py not found (an installed package run "
                    "outside the source tree)")
    r = subprocess.run([sys.executable, ABI_PY, "check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_module_constants_are_the_generated_ones():
    consts = generated_constants()
    assert len(consts) > 80
    for k, v in consts.items():
        assert getattr(cap, k) == v, k
    ours = {k for k in dir(cap) if re.fullmatch(r"TFT_[A-Z0-9_]+", k)}
    assert ours == set(consts)


# ---- the library's tables against the generated constants --------------------

def test_option_table_agrees_with_the_constants():
    opts = generated_constants("TFT_OPT_")
    assert cap.tft_option_count() == len(opts)
    table = trifocal.option_table()
    assert len(table) == len(opts)
    for const, key in opts.items():
        name = const[len("TFT_OPT_"):].lower()
        info = table[name]
        assert info.key == key and info.name == name
        k = ctypes.c_int()
        cap.tft_option_key(name.encode(), ctypes.byref(k))
        assert k.value == key
        cap.tft_option_key(name.replace("_", "-").encode(), ctypes.byref(k))
        assert k.value == key                  # '-' and '_' alike
        assert cap.tft_option_help(key)
    assert list(table) == [c[len("TFT_OPT_"):].lower() for c in opts]
    with pytest.raises(trifocal.InvalidArgument):
        cap.tft_option_key(b"no_such_option", ctypes.byref(ctypes.c_int()))
    assert cap.tft_option_help(len(opts) + 1) is None


# enum options -> the prefix of the constants naming their values
ENUM_PREFIXES = {"camera_method": "TFT_CAMERAS_", "loss": "TFT_LOSS_",
                 "ransac_sampler": "TFT_SAMPLER_",
                 "epipoles": "TFT_EPIPOLES_"}


def test_enum_value_names_round_trip():
    table = trifocal.option_table()
    enums = {n for n, i in table.items() if i.type == "enum"}
    assert enums == set(ENUM_PREFIXES)
    for name, prefix in ENUM_PREFIXES.items():
        info = table[name]
        consts = generated_constants(prefix)
        assert len(info.values) == len(consts)
        for const, value in consts.items():
            label = cap.tft_option_value_name(info.key, value).decode()
            # the library's name is the constant's suffix, '-' for '_'
            assert label == const[len(prefix):].lower().replace("_", "-")
            v = ctypes.c_double()
            cap.tft_option_value(info.key, label.encode(), ctypes.byref(v))
            assert v.value == value
            cap.tft_option_value(info.key, label.replace("-", "_").encode(),
                                 ctypes.byref(v))
            assert v.value == value
            assert info.decode(value) == label
            assert info.encode(label) == value
        assert cap.tft_option_value_name(info.key, len(consts)) is None
    with trifocal.Problem() as p:
        for name, info in table.items():
            assert p.get_option(name) == info.default


def test_option_types_and_ranges_are_consistent():
    for info in trifocal.option_table().values():
        assert info.type in ("int", "real", "enum")
        assert info.min <= info.max
        if info.type == "real":
            assert isinstance(info.default, float)
        elif info.type == "int":
            assert isinstance(info.default, int)
            assert info.min <= info.default <= info.max


def test_status_families_agree_with_the_error_classes():
    codes = generated_constants("TFT_ERR_")
    assert codes["TFT_ERR_OUT_OF_RANGE"] == 20
    for const, code in codes.items():
        base = cap.status_base(code)
        assert base in codes.values()
        assert cap.status_base(base) == base, const   # one level
        cls = trifocal._errors.error_class(code)
        assert cls.code == code
        assert issubclass(cls, trifocal._errors.error_class(base)), const
    degenerate = {c for c in codes.values()
                  if cap.status_base(c) == gen.TFT_ERR_DEGENERATE}
    invalid = {c for c in codes.values()
               if cap.status_base(c) == gen.TFT_ERR_INVALID_ARGUMENT}
    assert degenerate == {7, 14, 15, 16, 19}
    assert invalid == {1, 17, 18, 20}
    assert cap.status_base(gen.TFT_ERR_AT_INFINITY) == 21    # its own


def test_min_or_max_options_take_only_their_bounds():
    """An option flagged TFT_OPTION_MIN_OR_MAX takes its min and its max
    and nothing between (equations_per_point: 4 or 9); the others take
    their whole range."""
    table = trifocal.option_table()
    flagged = [name for name, i in table.items() if i.min_or_max]
    assert flagged == ["equations_per_point"]
    info = table["equations_per_point"]
    assert (info.min, info.max) == (4, 9) and info.default in (4, 9)
    with trifocal.Problem() as p:
        for name in flagged:
            lo, hi = table[name].min, table[name].max
            p.set_option(name, lo)
            p.set_option(name, hi)
            assert p.get_option(name) == hi
            for between in range(int(lo) + 1, int(hi)):
                with pytest.raises(trifocal.InvalidArgument, match=name):
                    p.set_option(name, between)
            assert p.get_option(name) == hi
        p.set_option("max_iterations", 7)           # unflagged: a range
        assert p.get_option("max_iterations") == 7


def test_enum_name_helpers_read_the_constants():
    assert cap.constants("TERM") == [("convergence", 0),
                                     ("no_convergence", 1), ("failure", 2)]
    assert dict(cap.constants("RESIDUALS")) == {"linear": 0, "refined": 1}


def test_typed_dicts_cover_every_key_constant():
    from trifocal import _figures
    for td, prefix in ((trifocal.Refinement, "INFO"),
                       (trifocal.RobustInfo, "RINFO"),
                       (trifocal.Diagnostics, "DIAG")):
        names = [n for n, _ in cap.constants(prefix)]
        assert list(td.__annotations__) == names, prefix
    assert [n for n, _, _ in _figures._REFINE] == \
        [n for n, _ in cap.constants("INFO")]


# ---- versions, strings, raw calls ----------------------------------------------

def test_versions():
    assert trifocal.library_version() == gen.VERSION == trifocal.__version__
    assert cap.tft_version_number() == (gen.TFT_VERSION_MAJOR * 1000000 +
                                        gen.TFT_VERSION_MINOR * 1000 +
                                        gen.TFT_VERSION_PATCH)
    assert cap.tft_abi_version() == cap.TFT_ABI_VERSION == 1


def test_strings():
    assert trifocal.strerror(0) == "success"
    assert trifocal.strerror(-5) == "unknown status code"
    assert cap.tft_errmsg(None) == b"no handle (NULL)"
    h = cap.problem_create()
    try:
        assert cap.tft_errmsg(h) == b""
        with pytest.raises(trifocal.TooFew) as ei:
            cap.tft_solve(h)
        assert ei.value.message == cap.tft_errmsg(h).decode()
    finally:
        cap.tft_problem_destroy(h)


def test_raw_layer_errors_and_null_for_empty():
    """The thin layer raises for the library's own argument checks; NULL
    with a count of 0 is a no-op."""
    h = cap.problem_create()
    try:
        with pytest.raises(trifocal.InvalidArgument) as ei:
            cap.tft_add_points(h, None, 3)          # NULL
        assert ei.value.message.endswith("points array")
        cap.tft_add_points(h, None, 0)              # empty: a no-op
        cap.tft_add_lines(h, None, 0)
        cap.tft_add_text(h, None, 0, None)
        with pytest.raises(trifocal.NotSolved):     # no features: no mask
            cap.tft_get_inliers(h, None)
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_point_count(h, None)
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_problem_create(None)
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_add_text(h, None, 5, None)
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_tensor_from_cameras(None, None, None, None)
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_problem_clear(None)             # NULL handle
        with pytest.raises(trifocal.NotSolved):
            cap.tft_get_tensor(h, (ctypes.c_double * 27)())
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_workspace_size(1, 1, 8, ctypes.byref(ctypes.c_size_t()))
        assert cap.count(h) == (0, 0)
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_option_info(0, None, None, None, None, None, None)
    finally:
        cap.tft_problem_destroy(h)
    cap.tft_problem_destroy(None)                   # a no-op
    with trifocal.Problem() as p:                   # the same, one level up
        p.add_text("")
        p.add_text(b"# nothing\n")
        assert p.counts() == (0, 0)
        with pytest.raises(trifocal.NotSolved):
            p.inliers()


def test_seed_is_a_64_bit_argument():
    assert gen.PROTOTYPES["tft_solve_robust"][1][-1] == "uint64_t"
    assert cap.tft_solve_robust.argtypes[-1] is ctypes.c_uint64
