#!/usr/bin/env python3
"""Reads the build settings the shell scripts need, with Python's own TOML parser.

    webcfg.py shell               wasm-pack.toml as bash assignments (for `eval`)
    webcfg.py lock-version NAME   the version of crate NAME in Cargo.lock

Unknown or missing keys in wasm-pack.toml are errors, so the file cannot hold a
setting that nothing reads. Paths are checked here once, so the scripts can trust them.
"""

import shlex
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / "wasm-pack.toml"
KNOWN_TARGETS = ("web", "no-modules")

# section -> key -> expected type
SCHEMA = {
    "build": {
        "crate": str,
        "profile": str,
        "site": str,
        "out_dir": str,
        "out_name": str,
        "targets": list,
        "features": list,
    },
    "wasm-opt": {"enabled": bool, "args": list},
    "fast": {"enabled": bool, "profile": str, "wasm_opt_args": list, "features": list},
    "dist": {"dir": str, "page": str, "single_file": str},
}


class ConfigError(Exception):
    pass


def main(argv: list[str]) -> int:
    try:
        if argv[1:2] == ["shell"] and len(argv) == 2:
            print(shell_assignments(load_config()))
        elif argv[1:2] == ["lock-version"] and len(argv) == 3:
            print(lock_version(argv[2]))
        else:
            print(__doc__.strip(), file=sys.stderr)
            return 2
    except ConfigError as e:
        print(f"webcfg.py: {e}", file=sys.stderr)
        return 1
    return 0


def load_config() -> dict:
    """The checked settings of wasm-pack.toml, paths relative to the repo root."""
    try:
        raw = tomllib.loads(CONFIG.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise ConfigError(f"{CONFIG}: {e}") from e
    for section in raw:
        if section not in SCHEMA:
            raise ConfigError(f"{CONFIG.name}: unknown section [{section}]")
    cfg = {}
    for section, keys in SCHEMA.items():
        table = raw.get(section)
        if not isinstance(table, dict):
            raise ConfigError(f"{CONFIG.name}: missing section [{section}]")
        for key in table:
            if key not in keys:
                raise ConfigError(f"{CONFIG.name}: unknown key [{section}] {key}")
        for key, ty in keys.items():
            if key not in table:
                raise ConfigError(f"{CONFIG.name}: missing key [{section}] {key}")
            if not isinstance(table[key], ty):
                raise ConfigError(
                    f"{CONFIG.name}: [{section}] {key} must be a {ty.__name__}"
                )
            cfg[f"{section}.{key}"] = table[key]
    check(cfg)
    return cfg


def check(cfg: dict) -> None:
    def rel(key: str) -> Path:
        p = Path(cfg[key])
        if p.is_absolute() or ".." in p.parts or p == Path("."):
            raise ConfigError(f"{key} = {cfg[key]!r} must be a path inside the repo")
        return p

    crate, site, out_dir, dist = (rel(k) for k in ("build.crate", "build.site", "build.out_dir", "dist.dir"))
    if site not in out_dir.parents:
        raise ConfigError(f"build.out_dir ({out_dir}) must lie inside build.site ({site})")
    if dist == site or dist in site.parents or site in dist.parents:
        raise ConfigError(f"dist.dir ({dist}) and build.site ({site}) must not overlap")
    if cfg["dist.single_file"]:
        single = rel("dist.single_file")
        if dist not in single.parents or single.suffix != ".html":
            raise ConfigError(f"dist.single_file ({single}) must be an .html file inside dist.dir ({dist})")
        if "no-modules" not in cfg["build.targets"]:
            raise ConfigError('dist.single_file needs "no-modules" in build.targets')
    rel("dist.page")
    targets = cfg["build.targets"]
    if not targets or any(t not in KNOWN_TARGETS for t in targets) or len(set(targets)) != len(targets):
        raise ConfigError(f"build.targets must be distinct values among {KNOWN_TARGETS}, got {targets}")
    for key in ("wasm-opt.args", "fast.wasm_opt_args", "build.features", "fast.features"):
        if not all(isinstance(a, str) for a in cfg[key]):
            raise ConfigError(f"{key} must be a list of strings")
    if cfg["fast.enabled"] and "no-modules" not in cfg["build.targets"]:
        raise ConfigError('fast.enabled needs "no-modules" in build.targets (the page loads the no-modules glue)')
    if cfg["fast.enabled"] and cfg["fast.profile"] == cfg["build.profile"]:
        raise ConfigError("fast.profile must differ from build.profile (else the two modules are the same)")
    name = cfg["build.out_name"]
    if not name or "/" in name or name.startswith("."):
        raise ConfigError(f"build.out_name = {name!r} must be a plain file name")
    manifest = ROOT / crate / "Cargo.toml"
    try:
        parsed = tomllib.loads(manifest.read_text(encoding="utf-8"))
        pkg = parsed["package"]["name"]
    except (OSError, KeyError, tomllib.TOMLDecodeError) as e:
        raise ConfigError(f"build.crate: cannot read the package name from {manifest}: {e}") from e
    declared = parsed.get("features", {})
    for key in ("build.features", "fast.features"):
        unknown = [f for f in cfg[key] if f not in declared or f == "default"]
        if unknown:
            raise ConfigError(f"{key}: {unknown} not among the features of {manifest}: {sorted(declared)}")
    cfg["build.package"] = pkg
    # cargo names the artifact after the lib target, which defaults to the package name
    cfg["build.artifact"] = pkg.replace("-", "_") + ".wasm"


def shell_assignments(cfg: dict) -> str:
    q = shlex.quote
    lines = [
        f"CFG_CRATE={q(cfg['build.crate'])}",
        f"CFG_PACKAGE={q(cfg['build.package'])}",
        f"CFG_ARTIFACT={q(cfg['build.artifact'])}",
        f"CFG_PROFILE={q(cfg['build.profile'])}",
        f"CFG_SITE={q(cfg['build.site'])}",
        f"CFG_OUT_DIR={q(cfg['build.out_dir'])}",
        f"CFG_OUT_NAME={q(cfg['build.out_name'])}",
        "CFG_TARGETS=(" + " ".join(q(t) for t in cfg["build.targets"]) + ")",
        f"CFG_FEATURES={q(','.join(cfg['build.features']))}",
        f"CFG_FAST_FEATURES={q(','.join(cfg['fast.features']))}",
        f"CFG_WASM_OPT_ENABLED={1 if cfg['wasm-opt.enabled'] else 0}",
        "CFG_WASM_OPT_ARGS=(" + " ".join(q(a) for a in cfg["wasm-opt.args"]) + ")",
        f"CFG_FAST_ENABLED={1 if cfg['fast.enabled'] else 0}",
        f"CFG_FAST_PROFILE={q(cfg['fast.profile'])}",
        "CFG_FAST_WASM_OPT_ARGS=(" + " ".join(q(a) for a in cfg["fast.wasm_opt_args"]) + ")",
        f"CFG_DIST_DIR={q(cfg['dist.dir'])}",
        f"CFG_DIST_PAGE={q(cfg['dist.page'])}",
        f"CFG_SINGLE_FILE={q(cfg['dist.single_file'])}",
    ]
    return "\n".join(lines)


def lock_version(name: str) -> str:
    lock = ROOT / "Cargo.lock"
    try:
        packages = tomllib.loads(lock.read_text(encoding="utf-8")).get("package", [])
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise ConfigError(f"{lock}: {e}") from e
    versions = sorted({p["version"] for p in packages if p.get("name") == name})
    if len(versions) != 1:
        raise ConfigError(f"Cargo.lock holds {len(versions)} versions of {name}: {versions}")
    return versions[0]


if __name__ == "__main__":
    sys.exit(main(sys.argv))
