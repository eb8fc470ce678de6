"""Jobs: sample -> IK -> export, hooks, manifest, resume, shards, local workers and Ray."""

from motiongen.pipeline.plan import plan
from motiongen.pipeline.run import RunSummary, load_job, run_job

__all__ = ["RunSummary", "load_job", "plan", "run_job"]
