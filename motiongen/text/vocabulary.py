"""The words :mod:`motiongen.text` knows: synonyms, motion words, stop words, pace and direction words.

Everything here is written in *lemma* form (what simplemma gives for the word: "stair", not "stairs"),
so a table entry matches every inflection of the word; ``tests/text/test_vocabulary.py`` checks that.

A prompt word is one of:

* a **stop word** (:data:`STOP_WORDS`), a **person** (:data:`PERSON_WORDS`: who moves is no part of
  the motion) or an **animation word** (:data:`ANIMATION_WORDS`: "idle", "loop", "cycle"): ignored;
* a **pace** word (:data:`PACE_WORDS`): the part's pace, "slow" or "fast";
* a **length**: a number followed by a time unit (:data:`TIME_UNITS`), "for 3 seconds", "2.5 s";
* a **phrase** of the lexicon (:data:`LEXICON`): a *concept* (the synonyms stairs/steps/staircase share
  the concept "step") with the concepts it implies ("sneak" is stealth and implies walk) and a pace it
  implies ("sprint" is a fast run). A concept is a **motion** (:data:`MOTIONS`, the verbs that start a
  part and must be matched), **soft** (:data:`SOFT`: particles, body parts, places, generic objects,
  numbers; they refine a match when takes mention them and are ignored when none does) or otherwise
  **required** (objects and directions: "ladder", "left", "soccer"; a part whose takes lack one is refused);
* anything else is a word the data may or may not have: its lemma is the concept.

:data:`RELATED` names, for motions no take has, the concepts of the nearest ones (the suggestions of a
refusal).
"""

from __future__ import annotations

#: bump when a table changes: part of an index's fingerprint (a persisted index is rebuilt)
VOCABULARY_VERSION = 1

# ---- words that are ignored -------------------------------------------------------------------------

#: function words, in surface and lemma form (checked before and after lemmatisation)
STOP_WORDS = frozenset("""
a an the this that these those some any each every all both his her their its my your our
i im me he she they it we you him them
be is are was were been being am do does did doing done have has had having get gets got
will would can could should shall may might must lets let please
to at on in into onto from of with by for as like about across along through toward towards via within
upon near beside behind between next there here where when what which who how while de en la le
and or but so also too just very really quite bit little lot few several many much more most etc
now first start starts started begin begins begun continue continues keep keeps keeping try tries trying
go goes going went gone come comes coming make makes making perform performs performing show shows
time times once twice repeatedly repeat continuously constantly
normal normally regular typical generic default standard basic simple natural naturally realistic
realistically nice cool good
""".split())

#: skipped inside phrases ("climb the stairs", "sit on the floor"); stop words like the rest
ARTICLES = frozenset("a an the his her their my your its our some".split())

#: who moves: ignored ("a soldier waves" is a wave)
PERSON_WORDS = frozenset("""
person people man men woman women guy guys lady boy girl kid child someone somebody character npc npcs
actor actress human subject player hero villain enemy guard soldier civilian figure avatar mannequin
dude cop police policeman officer referee ref crowd bystander pedestrian worker athlete
""".split())

#: person words that say which motion ("a dancer", "the boxer"): they imply the concept
PERSON_MOTIONS = {
    "dancer": "dance", "ballerina": "dance", "boxer": "boxing", "runner": "run", "jogger": "run",
    "sprinter": "run", "walker": "walk", "jumper": "jump", "climber": "climb", "gymnast": "acrobatics",
    "acrobat": "acrobatics", "karateka": "martial_arts", "fencer": "swordplay", "swordsman": "swordplay",
    "mime": "pantomime",
}

#: words of animation jargon that say nothing about the motion ("a boxing idle", "walk cycle")
ANIMATION_WORDS = frozenset("""
animation anim anims loop looping looped loopable cycle cycles clip clips mocap motion movement move
moves sequence take idle action animate
""".split())

#: words that say "not": the matcher cannot honour them, so a prompt with one is refused
NEGATIONS = frozenset("not no dont doesnt without never cant cannot nor".split())

# ---- pace, lengths, numbers --------------------------------------------------------------------------

PACE_WORDS = {
    **{w: "slow" for w in "slow slowly gently gentle leisurely calmly calm lazily lazy relaxed unhurried "
       "sluggishly sluggish casual casually".split()},
    **{w: "fast" for w in "fast quickly quick rapidly rapid briskly brisk energetically energetic hard "
       "swiftly swift hurriedly hastily speedily speedy vigorously".split()},
}

#: a number followed by one of these is a length in seconds (the value: seconds per unit)
TIME_UNITS = {"s": 1.0, "sec": 1.0, "secs": 1.0, "second": 1.0, "seconds": 1.0,
              "min": 60.0, "mins": 60.0, "minute": 60.0, "minutes": 60.0}

NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
                "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "fifteen": 15, "twenty": 20,
                "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60, "ninety": 90}

# ---- splitting a prompt into parts ---------------------------------------------------------------------

#: word sequences that always end a part ("walk, then run"); "and" ends one only between two motions
SEPARATORS = (("and", "then"), ("after", "that"), ("and", "after", "that"), ("followed", "by"),
              ("then",), ("afterwards",), ("afterward",), ("finally",), ("later",))
PUNCTUATION = frozenset(",;.!?")

# ---- the lexicon ------------------------------------------------------------------------------------------
# phrase (lemmas, space-separated) -> (concept, implied concepts, implied pace). Built by the helpers
# below so that a table line reads like "these words mean that".

LEXICON: dict[str, tuple[str, tuple[str, ...], str | None]] = {}


def _means(concept: str, phrases: str, implies: tuple[str, ...] = (), pace: str | None = None) -> None:
    """Each comma-separated phrase of ``phrases`` means ``concept`` (and implies ``implies``, ``pace``)."""
    for phrase in phrases.split(","):
        key = " ".join(phrase.split())
        if key:
            LEXICON[key] = (concept, tuple(implies), pace)


# walking, running
_means("walk", "walk, march, stride, walk cycle, patrol")
_means("walk", "stroll, amble, wander, saunter, trudge, mosey", pace="slow")
_means("run", "run, run jog")
_means("run", "jog", pace="slow")
_means("run", "sprint, dash, race", pace="fast")
_means("stealth", "stealthily, stealthy, stealth, quietly, tiptoe, on tiptoe")
_means("stealth", "sneak, creep, prowl, sneak up", implies=("walk",))
_means("uneven", "uneven, rough, bumpy, rocky, rugged")
_means("exaggerate", "exaggerate, exaggeratedly")
_means("stop", "stop, halt, sudden stop, quick stop")
_means("sidestep", "side step, sidestep, strafe, sideways, step sideways, sideways step, step aside")
# jumping
_means("jump", "jump, bounce")
_means("hop", "hop", implies=("jump",))
_means("leap", "leap, jete, grand jete", implies=("jump",))
_means("high_jump", "high jump", implies=("jump",))
_means("jumping_jack", "jump jack, star jump", implies=("jump", "exercise"))
# dance and acrobatics
_means("dance", "dance, ballet, boogie")
_means("pirouette", "pirouette", implies=("spin", "dance"))
_means("spin", "spin, twirl, whirl, spin around")
_means("cartwheel", "cartwheel, cart wheel")
_means("roll", "roll, forward roll, dive roll")
_means("dive", "dive, dove")
_means("balance", "balance, stand one leg, stand one foot, balance one leg, balance one foot")
_means("acrobatics", "acrobatics, acrobatic, gymnastics, gymnastic")
_means("hang", "hang, dangle")
# fighting
_means("kick", "kick")
_means("front_kick", "front kick", implies=("kick", "martial_arts"))
_means("roundhouse", "roundhouse, roundhouse kick, mawashigeri, mawashi geri", implies=("kick", "martial_arts"))
_means("side_kick", "side kick, yokogeri, yoko geri", implies=("kick", "martial_arts"))
_means("punch", "punch, strike, jab, uppercut, throw punch")
_means("lunge_punch", "oiduki, oi zuki, oizuki, lunge punch", implies=("punch", "martial_arts"))
_means("block", "block, syutouuke, shuto uke, knife hand block", implies=("martial_arts",))
_means("kata", "kata, heiansyodan, heian shodan, empi", implies=("martial_arts",))
_means("martial_arts", "martial_arts, martial art, karate, kung fu, kungfu")
_means("boxing", "boxing, spar, shadowbox, shadow box, fistfight, fist fight", implies=("punch", "fight"))
_means("fight", "fight, brawl, combat")
_means("swordplay", "swordplay, sword, sword fight, swing sword, fencing",
       implies=("fight",))
# sitting, standing, climbing
_means("sit", "sit, sit down, take seat")
_means("stand_up", "stand up, stand, get up, rise, rise up")
_means("stool", "stool, stepstool, step stool, high stool, chair, seat, bench")
_means("climb", "climb, climb up, ascend")
_means("step", "step, stair, staircase, stairway, stairs")
_means("step", "upstairs, walk up stair, go up stair, run up stair", implies=("climb",))
_means("ladder", "ladder")
_means("on_floor", "on floor, on ground, onto floor, onto ground")
# arms and hands
_means("wave", "wave, wave hello, wave goodbye, wave hand, wave arm")
_means("point", "point, point at, point finger")
_means("direct_traffic", "direct traffic, traffic, direct")
_means("signal", "signal, hand signal, gesture, gesticulate")
_means("pick_up", "pick up, pick, scoop, scoop up, lift, lift up")
_means("grab", "grab, seize, snatch, grab something")
_means("reach", "reach, reach up, reach for, reach out")
_means("bend", "bend")
_means("bend_over", "bend over, bend down, stoop, bend forward", implies=("bend",))
_means("bend_back", "bend back, bend backward, bend backwards, arch back", implies=("bend",))
_means("twist", "twist, side twist")
_means("swing", "swing")
_means("wash", "wash, clean, scrub, wipe, shower, bathe")
_means("mop", "mop, mop up", implies=("wash",))
_means("window", "window")
_means("self", "self, oneself, yourself, himself, herself, themselves, myself")
_means("drink", "drink, sip, gulp")
_means("soda", "soda, coke, cola, water, beer, juice, bottle")
_means("bottlecap", "bottlecap, bottle cap, cap, lid")
_means("screw", "screw, unscrew, open bottle, twist open")
_means("laugh", "laugh, giggle, chuckle, crack up")
_means("duck", "duck, crouch, duck under, duck down", implies=("under",))
_means("under", "under, underneath, beneath")
# pantomime, animals, the rest of the takes
_means("pantomime", "pantomime, mime, act like, pretend, imitate, impersonate, act as, animal_pantomime")
_means("dinosaur", "dinosaur, t rex, trex, dino")
_means("dog", "dog, puppy, hound")
_means("chicken", "chicken, hen, rooster")
_means("prairie_dog", "prairie dog")
_means("teapot", "teapot, little teapot, nursery rhyme, im little teapot")
_means("motorcycle", "motorcycle, motorbike, ride motorcycle, ride motorbike, ride on motorcycle")
_means("soccer", "soccer, football")
_means("basketball", "basketball")
_means("exercise", "exercise, workout, work out, calisthenics, fitness")
_means("sport", "sport")
_means("range_of_motion", "range_of_motion, range of motion")
_means("turn", "turn, turn step, rotate, u turn, tourant, en tourant")
_means("veer", "veer, curve, swerve, arc", implies=("turn",))
_means("backward", "backward, backwards, in reverse")
# the clip's own option (--in-place), not something a take says: refines nothing, never refuses
_means("in_place", "in place, on spot, on the spot, on same spot, in same place")
_means("forward", "forward, forwards, ahead")
# motions no take of subset.tsv has: known here so that "and" splits at them and a refusal can name
# what is nearest (RELATED); an index whose takes do have them matches them like any other word
_means("push_up", "push up, pushup, press up")
_means("sit_up", "sit up, situp, crunch")
_means("pull_up", "pull up, pullup, chin up")
_means("handstand", "handstand, hand stand, headstand, head stand")
_means("flip", "flip, backflip, back flip, frontflip, front flip, somersault, tumble")
_means("bike", "bike, bicycle, cycling, ride bike, ride bicycle")
_means("tai_chi", "tai chi, taichi")

#: concepts that are motions: a part needs one (or else its required words become its motions), "and"
#: splits only between two of them, and a take's motions that the prompt did not ask for make it less
#: pure (see :func:`motiongen.text.parse.parse_prompt`)
MOTIONS = frozenset("""
walk run stealth stop sidestep jump hop leap high_jump jumping_jack dance pirouette spin cartwheel roll
dive balance hang kick front_kick roundhouse side_kick punch lunge_punch block kata boxing fight swordplay
sit stand_up climb wave point direct_traffic signal pick_up grab reach bend bend_over bend_back twist swing wash mop drink
screw laugh duck pantomime exercise arabesque glissade lean fold curl arch hold motorcycle
swim drive ride fly crawl throw catch push pull carry drag fall trip lie sleep skate ski surf shoot aim
reload talk speak cry sing clap bow salute kneel squat lunge push_up sit_up pull_up golf eat type write
cook limp stagger shuffle hide dodge vault slide skip gallop hike tumble flip handstand yoga stretch
pray sweep vacuum dig chop hammer paint juggle dribble bat pitch serve stab slash parry tackle wrestle
grapple die faint collapse shrug nod cheer celebrate hug kiss shake knock sneeze cough yawn stumble
bike tai_chi play smoke text phone open close hunt dig crouchwalk
""".split())

#: concepts that refine a match but never make one: particles, body parts, places, generic objects,
#: numbers. When no take mentions one it is ignored ("pick up a box from the floor")
SOFT = frozenset("""
up down over under out off back around forward away high low air side front other small grand static
arm leg foot hand head knee elbow chin ankle hip ear shoulder body finger toe fist
floor ground room street road sidewalk park field area stage in_place hallway corridor house city
town scene distance
box crate package parcel bag thing object item stuff something anything obstacle hurdle bar wall table
door fence log rock
hello goodbye hi bye sudden suddenly degree pose heavy light big large tiny huge long short
""".split())

#: for a motion no take has: concepts of the nearest ones the data may have (a refusal's suggestions)
RELATED: dict[str, tuple[str, ...]] = {
    "swim": ("fish", "whale", "snake"), "fly": ("chicken",), "crawl": ("dog", "pantomime"),
    "golf": ("swordplay", "swing", "sport"), "bat": ("swordplay", "swing"), "pitch": ("punch",),
    "throw": ("punch", "kick"), "catch": ("grab", "reach"), "dribble": ("basketball", "soccer"),
    "serve": ("swing",), "sweep": ("mop", "wash"), "vacuum": ("mop", "wash"), "dig": ("mop",),
    "handstand": ("cartwheel", "balance"), "flip": ("cartwheel", "roll", "dive"), "tumble": ("roll", "cartwheel"),
    "vault": ("jump", "roll"), "slide": ("duck", "roll"), "dodge": ("duck",), "hide": ("duck", "stealth"),
    "drive": ("motorcycle",), "ride": ("motorcycle",), "bike": ("motorcycle",),
    "push_up": ("exercise", "jumping_jack"), "sit_up": ("exercise", "jumping_jack"),
    "pull_up": ("hang", "exercise"), "squat": ("duck", "exercise"), "lunge": ("exercise", "lean"),
    "stretch": ("reach", "exercise"), "yoga": ("balance", "exercise"), "tai_chi": ("kata", "balance"),
    "fall": ("roll", "dive", "duck"), "trip": ("roll",), "stumble": ("roll",), "collapse": ("sit",),
    "faint": ("sit",), "die": ("roll",), "lie": ("sit",), "sleep": ("sit",), "kneel": ("sit", "bend"),
    "skate": ("walk",), "ski": ("walk",), "limp": ("walk",), "stagger": ("walk",), "shuffle": ("walk",),
    "hike": ("walk", "uneven"), "skip": ("hop",), "gallop": ("run",), "backward": ("walk", "turn"),
    "shoot": ("point",), "aim": ("point",), "talk": ("laugh", "wave"), "speak": ("laugh", "wave"),
    "cry": ("laugh",), "sing": ("teapot",), "clap": ("wave",), "cheer": ("wave", "jump"), "salute": ("wave",),
    "bow": ("bend",), "hug": ("reach",), "stab": ("swordplay",), "slash": ("swordplay",),
    "parry": ("swordplay", "block"), "tackle": ("boxing",), "wrestle": ("boxing", "fight"),
    "grapple": ("boxing",), "carry": ("pick_up",), "push": ("pick_up",), "pull": ("pick_up",),
    "drag": ("pick_up",), "eat": ("drink",), "guitar": ("pantomime",), "zombie": ("walk",),
    "juggle": ("pantomime",),
}
