# CesiumMan's joints have no names (the glTF nodes are unnamed: motiongen calls them joint<node>); this map file
# places them, read off the rest pose (it faces +X, so its left side is -Z).
joints:
  Hips: joint2
  Spine0: joint11
  Spine1: joint12
  Neck: joint19
  Head: joint20
  LeftUpLeg: joint7
  LeftLeg: joint8
  LeftFoot: joint9
  LeftToeBase: joint10
  RightUpLeg: joint3
  RightLeg: joint4
  RightFoot: joint5
  RightToeBase: joint6
  LeftArm: joint16
  LeftForeArm: joint17
  LeftHand: joint18
  RightArm: joint13
  RightForeArm: joint14
  RightHand: joint15
