# Prompts a game developer might type, written from ../shared/data/cmu/subset.tsv (the take index: the
# descriptions and tags of its 260 takes), and the takes that answer each one.
#
# Each `parts` entry is one expected part of the prompt (in order): a space-separated list of take ids
# (motion_id in subset.tsv) that are correct answers for that part; "@name" stands for a group below.
# A part is answered correctly when at least one correct take is matched and at least 60 % of the
# matched seconds come from correct takes. Matched against the shipped genmm bank (200 of the 260 takes),
# only the correct takes the bank holds count; a prompt with a part none of whose correct takes is in
# the bank must be refused there (tests/text/test_prompts.py works this out from the ids).
#
# `lacking` prompts ask for motion that no take in subset.tsv holds; they must be refused, naming the
# words, with suggestions of what the data does have.
#
# `holdout` and `holdout_lacking` were written first, before any matching code existed, and were not
# looked at while the synonym table and the matcher were tuned: their accuracy is reported separately.

groups:
  walk: >-
    02_01 02_02 03_01 03_02 03_03 05_01 06_01 07_01 07_02 07_03 07_05 07_06 07_07 07_08 07_09 07_10 07_11
    08_01 08_02 08_03 08_05 08_06 08_07 08_08 08_09 08_10 08_11 10_04 12_01 12_02 12_03 16_11 16_13 16_14
    16_15 16_16 16_17 16_18 16_19 16_21 16_22 16_23 16_24 16_25 16_26 16_27 16_29 16_30 16_31 16_32 16_33
    16_34 16_47 16_58 17_03 26_01 27_01 29_01 32_01 32_02 35_01 35_02 35_03 35_05 35_06 35_07 35_08 35_09
    35_10 35_11 35_13 35_14 35_15 35_16 35_28 35_30 35_31 35_32 35_33 35_34 49_01
  run: >-
    02_03 09_01 09_02 09_03 09_05 09_06 09_07 09_08 09_09 09_10 09_11 16_08 16_35 16_37 16_38 16_39 16_40
    16_41 16_42 16_43 16_45 16_46 16_48 16_49 16_50 16_51 16_53 16_54 16_55 16_56 16_57 35_17 35_18 35_19
    35_21 35_22 35_23 35_24 35_25 35_26 49_05 127_03 127_05 127_06 127_07 127_08 127_09 127_10 127_11
    127_13 127_14 127_15 127_16 127_17 127_18 127_19 127_21 127_22 127_23 127_24 127_25 127_26 127_27
    127_29 127_30 127_31 127_32 127_33 127_34 127_35 127_37 127_38
  # turning or curving left / right, walking or running (side steps are not turns)
  left_turn: 16_11 16_17 16_18 16_23 16_24 16_27 16_37 16_38 16_41 16_42 16_48 16_51 127_11 127_15
  right_turn: 16_13 16_14 16_19 16_25 16_26 16_29 16_30 16_39 16_40 16_43 16_49 16_50 16_53 16_54 127_09 127_10 127_16
  run_right: 16_39 16_40 16_43 16_49 16_50 16_53 16_54 127_09 127_10 127_16
  duck_under: 127_29 127_30 127_31 127_32 127_37 127_38
  cartwheel: 49_06 49_07 49_08 05_06
  laugh: 14_17 14_18 14_19
  drink: 14_04 14_05 14_37
  ladder: 14_33 14_34 14_35
  swordplay: 02_07 02_08 02_09
  pirouette: 05_02 05_06 05_07 05_11 05_13
  uneven: 03_01 03_02 03_03
  balance: 49_18 49_19 49_22
  basketball: 29_02 29_07
  stand_up: 14_27 14_28 14_29 14_32 14_36
  jumping_jacks: "14_20"
  # used by the development prompts below (written after the holdout ones)
  wave: 14_24 14_25 14_26
  sit: 14_27 14_28 14_29 14_30 14_32 14_36
  rise: 02_06 14_27 14_28 14_29 14_32 14_36
  boxing: 02_05 14_02 17_10
  punch: 02_05 14_02 17_10 135_09
  dance: >-
    05_02 05_03 05_05 05_06 05_07 05_08 05_09 05_10 05_11 05_13 05_14 05_15 05_16 05_17 05_18 05_19
    49_09 49_10 49_11 49_13 49_14 49_15 49_16 49_17 49_22
  jump: >-
    01_01 14_07 14_08 14_09 14_20 16_01 16_02 16_03 16_05 16_06 16_07 16_09 16_10 49_02 49_03 127_21 127_22
    127_25 127_26 127_27
  stop: 16_08 16_33 16_34 16_57 127_05 127_17 127_18 127_19 127_21 127_22
  leap: 05_05 05_06 05_07 05_08 05_13 05_16 05_17 05_18 05_19 49_05
  arabesque: 05_03 05_07 05_09 05_10 05_14 05_15 05_18 05_19 49_09 49_10 49_11 49_13 49_16
  kata: 135_02 135_03 135_06
  forward_jump: 01_01 16_05 16_06 16_07 16_09 16_10
  stealth: 14_07 14_08 14_09 17_03
  grab: 14_07 14_08 14_09
  reach_up: 14_07 14_08 14_09 14_20
  bend_over: 02_06 14_20
  dive_roll: 127_23 127_24
  jump_over: 127_25 127_26 127_27
  windows: 14_10 14_11 14_12
  mop: 14_13 14_15
  bottlecap: 14_04 14_05
  climb_steps: 14_21 14_22
  hop: 49_02 49_03
  motorcycle: 127_01 135_08
  teapot: 29_03 29_08
  spin: 05_02 05_06 05_07 05_11 05_13 49_21

# ---- written first, not tuned on ------------------------------------------------------------------
holdout:
  - {prompt: "the guard walks forward then turns left", parts: ["@walk", "@left_turn"]}
  - {prompt: "a kid does two cartwheels", parts: ["@cartwheel"]}
  - {prompt: "npc laughing out loud", parts: ["@laugh"]}
  - {prompt: "drink from a bottle", parts: ["@drink"]}
  - {prompt: "karate roundhouse kick", parts: ["135_07"]}
  - {prompt: "mime being an elephant", parts: ["29_20"]}
  - {prompt: "climb up a ladder", parts: ["@ladder"]}
  - {prompt: "sprint and duck under an obstacle", parts: ["@run", "@duck_under"]}
  - {prompt: "sword fighting", parts: ["@swordplay"]}
  - {prompt: "a dancer does a pirouette", parts: ["@pirouette"]}
  - {prompt: "walk on rough ground", parts: ["@uneven"]}
  - {prompt: "jogging in a curve to the right", parts: ["@run_right"]}
  - {prompt: "balance on one leg with arms out", parts: ["@balance"]}
  - {prompt: "referee basketball signals", parts: ["@basketball"]}
  - {prompt: "stand up from a stool", parts: ["@stand_up"]}
  - {prompt: "jumping jacks", parts: ["@jumping_jacks"]}

holdout_lacking:
  - do push-ups
  - throw a ball
  - crawl on all fours
  - play the guitar
  - fall down and get up

# ---- development prompts (tuned on) -------------------------------------------------------------
prompts:
  # the issue's own examples
  - {prompt: "walk then run", parts: ["@walk", "@run"]}
  - {prompt: "a character climbs stairs", parts: ["@climb_steps"]}
  - {prompt: "npc waves hello", parts: ["@wave"]}
  - {prompt: "sneak forward", parts: ["17_03"]}
  - {prompt: "kick a soccer ball", parts: ["11_01"]}
  - {prompt: "pick up a box from the floor", parts: ["02_06"]}
  - {prompt: "sit down on a chair then stand up", parts: ["@sit", "@rise"]}
  - {prompt: "jog then sprint", parts: ["@run", "@run"], pace: ["slow", "fast"]}
  - {prompt: "boxing idle", parts: ["@boxing"]}
  - {prompt: "hops on one foot", parts: ["@hop"], seconds: [4]}
  - {prompt: "a person lifts a box", parts: ["02_06"]}
  - {prompt: "a person walks slowly, then runs for 3 seconds and jumps", parts: ["@walk", "@run", "@jump"],
     seconds: [4, 3, 4], pace: ["slow", null, null]}
  - {prompt: "crouch", parts: ["@duck_under"]}
  - {prompt: "swing your legs while sitting", parts: ["14_29"]}
  # walking and running
  - {prompt: "slow walk", parts: ["@walk"], pace: ["slow"]}
  - {prompt: "walk for 2 seconds then run for 3 seconds", parts: ["@walk", "@run"], seconds: [2, 3]}
  - {prompt: "quickly walk, then slowly run", parts: ["@walk", "@run"], pace: ["fast", "slow"]}
  - {prompt: "walk with an exaggerated stride", parts: ["08_07"]}
  - {prompt: "walk on uneven terrain", parts: ["@uneven"]}
  - {prompt: "turn left", parts: ["@left_turn"]}
  - {prompt: "run to the right", parts: ["@run_right"]}
  - {prompt: "walk and veer right", parts: ["16_13 16_14 16_25 16_26"]}
  - {prompt: "walk in a 90 degree turn to the right", parts: ["16_19 16_29 16_30"]}
  - {prompt: "side step to the left", parts: ["127_13"]}
  - {prompt: "run then stop suddenly", parts: ["@run", "@stop"]}
  - {prompt: "run and duck underneath", parts: ["@run", "@duck_under"]}
  - {prompt: "run and jump over an obstacle", parts: ["@run", "@jump_over"]}
  - {prompt: "dive and roll", parts: ["@dive_roll", "@dive_roll"]}
  - {prompt: "tiptoe", parts: ["@stealth"]}
  - {prompt: "run and leap", parts: ["@run", "@leap"]}
  # jumping
  - {prompt: "jump three times", parts: ["@jump"], seconds: [4]}
  - {prompt: "high jump", parts: ["16_03"]}
  - {prompt: "jump forward", parts: ["@forward_jump"]}
  - {prompt: "jump up and down", parts: ["@hop"]}
  - {prompt: "jump up to grab something", parts: ["@grab"]}
  - {prompt: "do some exercise", parts: ["@jumping_jacks"]}
  - {prompt: "reach up", parts: ["@reach_up"]}
  - {prompt: "bend over", parts: ["@bend_over"]}
  # fighting
  - {prompt: "the boxer throws punches", parts: ["@punch"]}
  - {prompt: "karate front kick", parts: ["135_04"]}
  - {prompt: "martial arts kata", parts: ["@kata"]}
  - {prompt: "side kick", parts: ["135_11"]}
  - {prompt: "a karate punch", parts: ["135_09"]}
  - {prompt: "swordplay then walk", parts: ["@swordplay", "@walk"]}
  # everyday
  - {prompt: "wash the windows", parts: ["@windows"]}
  - {prompt: "mop the floor", parts: ["@mop"]}
  - {prompt: "wash yourself", parts: ["02_10"]}
  - {prompt: "drink a soda", parts: ["@drink"]}
  - {prompt: "open a bottle and drink", parts: ["@bottlecap", "@drink"]}
  - {prompt: "npc laughs", parts: ["@laugh"]}
  - {prompt: "climb a ladder", parts: ["@ladder"]}
  - {prompt: "traffic cop directs traffic", parts: ["@wave"]}
  - {prompt: "point at something", parts: ["@wave"]}
  - {prompt: "wave for three seconds", parts: ["@wave"], seconds: [3]}
  - {prompt: "ride a motorcycle", parts: ["@motorcycle"]}
  # dance and acrobatics
  - {prompt: "a dancer dances", parts: ["@dance"]}
  - {prompt: "ballet pirouette", parts: ["@pirouette"]}
  - {prompt: "dance an arabesque", parts: ["@arabesque"]}
  - {prompt: "do a cartwheel", parts: ["@cartwheel"]}
  - {prompt: "stand on one leg", parts: ["@balance"]}
  - {prompt: "spin around", parts: ["@spin"]}
  - {prompt: "hang on ropes", parts: ["49_21"]}
  # pantomime
  - {prompt: "act like a dog", parts: ["29_17"]}
  - {prompt: "pretend to be a chicken", parts: ["29_22"]}
  - {prompt: "dinosaur pantomime", parts: ["29_23"]}
  - {prompt: "mime a snake", parts: ["29_24"]}
  - {prompt: "act like a whale", parts: ["29_15"]}
  - {prompt: "i'm a little teapot", parts: ["@teapot"]}
  - {prompt: "hand signals like a basketball referee", parts: ["@basketball"]}

# motion that no take of subset.tsv holds
lacking:
  - swim
  - golf swing
  - do a handstand
  - sweep the floor
  - drive a car
  - ride a bike
  - walk backwards
  - zombie walk
  - tai chi
  - dribble a basketball
  - jump to the left
  - do a backflip
  - lie down on the floor
  - shoot a gun
  - climb a rope
  - sit on the floor
  - a soldier salutes
  - carry a box upstairs
  - clap your hands
  - kneel down

# ---- written after the tuning, then evaluated once and not tuned on ----------------------------------
late:
  - {prompt: "hero walks to the left", parts: ["16_11 16_23 16_24 16_17 16_18 16_27"]}
  - {prompt: "enemy runs and ducks under a beam", parts: ["@run", "@duck_under"]}
  - {prompt: "play a boxing match", parts: ["@boxing"]}
  - {prompt: "npc sitting on a stool", parts: ["@sit"]}
  - {prompt: "character gets up", parts: ["@rise"]}
  - {prompt: "karate kata", parts: ["@kata"]}
  - {prompt: "punch twice", parts: ["@punch"]}
  - {prompt: "dance a little", parts: ["@dance"]}
  - {prompt: "run fast then slow down and walk", parts: ["@run", "@walk"], pace: ["fast", "slow"]}
  - {prompt: "a person jogs for 10 seconds", parts: ["@run"], seconds: [10]}
  - {prompt: "leap over something", parts: ["@leap"]}
  - {prompt: "do jumping jacks for 5 s", parts: ["@jumping_jacks"], seconds: [5]}
  - {prompt: "walk up the stairs then climb a ladder", parts: ["@climb_steps", "@ladder"]}
  - {prompt: "waving both arms", parts: ["@wave"]}
  - {prompt: "grab something from a shelf", parts: ["@grab"]}
  - {prompt: "mime fishing", parts: ["29_19"]}
  - {prompt: "run left", parts: ["16_37 16_38 16_41 16_42 16_48 16_51 127_11 127_15"]}

late_lacking:
  - do yoga
  - throw a punch then shoot
  - hug someone
  - dig a hole
  - swim across the pool
  - juggle three balls
  - skip rope
  - ride a horse
