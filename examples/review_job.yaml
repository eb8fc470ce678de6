# A 24-clip batch to review in the gallery:
#   motiongen run examples/review_job.yaml --gallery        # then open review-out/index.html
#   motiongen run examples/review_job.yaml --redo review.json --gallery
output: ../review-out/
assets:
  - {group: walks,  kind: walk,   count: 6, seconds: 4, seed: 100, formats: [glb], name: "{group}/{group}_{seed}"}
  - {group: runs,   kind: run,    count: 6, seconds: 4, seed: 200, formats: [glb], name: "{group}/{group}_{seed}"}
  - {group: jumps,  kind: jump,   count: 4, seconds: 4, seed: 300, formats: [glb], name: "{group}/{group}_{seed}"}
  - {group: dances, kind: dance,  count: 4, seconds: 4, seed: 400, formats: [glb], name: "{group}/{group}_{seed}"}
  - {group: boxing, kind: boxing, count: 4, seconds: 4, seed: 500, formats: [glb], name: "{group}/{group}_{seed}"}
