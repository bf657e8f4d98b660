"""`mrmgen identify` as one job: (the experiment, its log written), the log read and checked, the
estimate, the configuration written. Every output is checked before the work starts, and each is
put in place whole (written beside, then renamed)."""

from __future__ import annotations

from pathlib import Path

from mrmgen.config import Chain, as_chain
from mrmgen.runtime.identification.estimate import Identification, Settings, identify
from mrmgen.runtime.identification.log import SUFFIXES, log_bytes, read_log
from mrmgen.runtime.identification.write import check_output, identified_text, source_text
from mrmgen.toml_writer import write_config

EXCITE_OPTIONS = ("duration", "seed", "overrides", "speed", "amplitude")


def identify_job(
    log,
    config,
    out_file=None,
    *,
    force: bool = False,
    excite: bool = False,
    settings: Settings | None = None,
    **experiment,
) -> Identification:
    """Identify from `log` (with `excite`: first run the experiment and write `log`); with
    `out_file`, write the configuration with the identified values there."""
    from mrmgen.errors import LogError

    chain: Chain = as_chain(config)
    settings = settings or Settings()
    log, out = Path(log), None if out_file is None else Path(out_file)
    source = Path(chain.source)
    if out is not None:
        source_text(chain)  # a file identify cannot edit is refused before the work
        check_output(out, force, {"configuration": source, "log": log})
    if excite:
        if log.suffix.lower() not in SUFFIXES:
            raise LogError(f"{log}: not a log: the name must end in .csv or .parquet")
        check_output(log, force, {"configuration": source} | ({"output": out} if out is not None else {}))
        from mrmgen.runtime.identification.excite import excite as run_experiment

        frame, _ = run_experiment(chain, **experiment)
        write_config(log_bytes(frame, SUFFIXES[log.suffix.lower()]), log)
    elif experiment:
        raise ValueError(f"{', '.join(sorted(experiment))}: options of the experiment, which needs excite=True")
    data = read_log(log, chain)
    result = identify(chain, data, settings)
    if out is not None:
        write_config(identified_text(chain, result, log.name), out)
    return result
