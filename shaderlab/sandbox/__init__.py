"""Children for untrusted work, all forked the same way (``fork``) and held to the same limits.

Three strategies over that one mechanism:

- ``job.run_isolated``: one job per child with any picklable arguments and result, its own
  process group, CPU-time, data and wall-clock limits; the GPU work of check, grade, render and
  ``lint --driver``. A ShaderlabError raised in the child is raised again in the parent;
  everything else that goes wrong is a ChildFailure value with a one-line message.
- ``worker.Workers``: warm workers, children forked once that make their GL context and then
  serve job after job over pipes, each job under the limits and with the messages of
  ``job.run_isolated``; a job that hits a limit or crashes ends its worker, and a fresh one
  serves the next. check and grade run their GPU work on them.
- ``batch.isolated_each``: lint's children, one per share of the files, all at once, results
  of plain values (marshal), None where a child died or hit its limit (the caller falls back).
  It imports nothing heavy: a pre-commit hook's lint starts it.

This package imports neither strategy itself, so that lint never loads the first one's modules.
"""
