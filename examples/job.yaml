# The README's job file: motiongen run examples/job.yaml (from the clone's root).
output: job-out/
chunk_size: 16            # clips sampled, solved and written together (bounds memory)
on_error: abort           # or warn: a failing hook skips that asset with a warning
assets:
  - group: batch
    model: genmm          # genmm (the default) | wgan-gp | vrnn | default | path/to/checkpoint.pt
    project: true         # wgan-gp/vrnn: re-make their clips from real motion patches
    count: 100
    seconds: 6
    seed: 1000            # clip i uses seed + i (or give `seeds: [...]`)
    formats: [glb, usdz]
    name: "{group}/{model}_{index:04d}"
    fps: 30
    mesh: true
    ik: {refine: false, clean_feet: true}
hooks:
  before_export:
    - hook: examples.hooks:ground_feet
  after_export:
    - hook: examples.hooks:add_metadata
      kwargs: {department: anim}
