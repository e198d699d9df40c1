MODULE Bristle
  ! bristle painting program Bristle: one module
  ! Strokes: examples/house.json
  ! Stroke file sha256: 753b58543e4bcabca9c9ca296fb5c0350877fe78304b8412c53d059031e3f9eb
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  ! Counts: 21 strokes, 13 dips, 13 wipes, 5 washes, 5 dries, 1568 moves
  ! Predicted cycle time (planner): 159.7 s (2.7 min)
  ! Controller: IRC5 (RobotWare 6); robot base in the world (set in the controller): [[0.000,0.000,0.000],[1.00000000,0.00000000,0.00000000,0.00000000]]
  ! bristle version: 0.1.0
  ! the brush (flat12: TCP at the bristle tip, z out of the brush) and the canvas (origin at a corner, z out of the surface)
  PERS tooldata tBrush := [TRUE,[[0.000,0.000,110.000],[1.00000000,0.00000000,0.00000000,0.00000000]],[0.120,[0.000,0.000,45.000],[1,0,0,0],0,0,0]];
  PERS wobjdata wCanvas := [FALSE,TRUE,"",[[500.000,-125.000,120.000],[0.70710678,0.00000000,0.00000000,0.70710678]],[[0,0,0],[1,0,0,0]]];
  CONST speeddata vTravelJoint := [498.0,500.0,5000,1000];
  CONST speeddata vResumeJ := [500.0,500.0,5000,1000];
  CONST speeddata vResumeL := [50.0,500.0,5000,1000];
  CONST speeddata vDip := [500.0,500.0,5000,1000];
  CONST speeddata vDip_v2 := [275.0,500.0,5000,1000];
  CONST speeddata vDip_v3 := [50.0,500.0,5000,1000];
  CONST speeddata vWipe := [500.0,500.0,5000,1000];
  CONST speeddata vWipe_v2 := [275.0,500.0,5000,1000];
  CONST speeddata vWipe_v3 := [50.0,500.0,5000,1000];
  CONST speeddata vApproach := [500.0,500.0,5000,1000];
  CONST speeddata vApproach_v2 := [275.0,500.0,5000,1000];
  CONST speeddata vApproach_v3 := [50.0,500.0,5000,1000];
  CONST speeddata vPaint := [100.0,500.0,5000,1000];
  CONST speeddata vWash := [500.0,500.0,5000,1000];
  CONST speeddata vWash_v2 := [275.0,500.0,5000,1000];
  CONST speeddata vWash_v3 := [50.0,500.0,5000,1000];
  CONST speeddata vDry := [50.0,500.0,5000,1000];
  CONST speeddata vDry_v2 := [500.0,500.0,5000,1000];
  CONST speeddata vDry_v3 := [275.0,500.0,5000,1000];
  CONST zonedata zB0_01 := [FALSE,0.01,0.01,0.01,0.002,0.01,0.002];
  CONST zonedata zB0_03 := [FALSE,0.03,0.04,0.04,0.004,0.04,0.004];
  CONST zonedata zB0_04 := [FALSE,0.04,0.06,0.06,0.006,0.06,0.006];
  CONST zonedata zB0_05 := [FALSE,0.05,0.08,0.08,0.007,0.08,0.007];
  CONST zonedata zB0_06 := [FALSE,0.06,0.09,0.09,0.009,0.09,0.009];
  CONST zonedata zB0_07 := [FALSE,0.07,0.11,0.11,0.011,0.11,0.011];
  CONST zonedata zB0_08 := [FALSE,0.08,0.12,0.12,0.012,0.12,0.012];
  CONST zonedata zB0_11 := [FALSE,0.11,0.17,0.17,0.017,0.17,0.017];
  CONST zonedata zB0_12 := [FALSE,0.12,0.18,0.18,0.018,0.18,0.018];
  CONST zonedata zB0_13 := [FALSE,0.13,0.20,0.20,0.019,0.20,0.019];
  CONST zonedata zB0_14 := [FALSE,0.14,0.21,0.21,0.021,0.21,0.021];
  CONST zonedata zB0_15 := [FALSE,0.15,0.22,0.22,0.022,0.22,0.022];
  CONST zonedata zB0_16 := [FALSE,0.16,0.24,0.24,0.024,0.24,0.024];
  CONST zonedata zB0_19 := [FALSE,0.19,0.29,0.29,0.028,0.29,0.028];
  CONST zonedata zB0_26 := [FALSE,0.26,0.39,0.39,0.039,0.39,0.039];
  CONST zonedata zB0_29 := [FALSE,0.29,0.43,0.43,0.043,0.43,0.043];
  CONST zonedata zB0_31 := [FALSE,0.31,0.46,0.46,0.046,0.46,0.046];
  CONST zonedata zB0_32 := [FALSE,0.32,0.48,0.48,0.048,0.48,0.048];
  CONST zonedata zB0_33 := [FALSE,0.33,0.49,0.49,0.050,0.49,0.050];
  CONST zonedata zB0_34 := [FALSE,0.34,0.51,0.51,0.051,0.51,0.051];
  CONST zonedata zB0_35 := [FALSE,0.35,0.52,0.52,0.052,0.52,0.052];
  CONST zonedata zB0_36 := [FALSE,0.36,0.54,0.54,0.054,0.54,0.054];
  CONST zonedata zB0_37 := [FALSE,0.37,0.55,0.55,0.056,0.55,0.056];
  CONST zonedata zB0_38 := [FALSE,0.38,0.57,0.57,0.057,0.57,0.057];
  CONST zonedata zB0_39 := [FALSE,0.39,0.58,0.58,0.058,0.58,0.058];
  CONST zonedata zB0_4 := [FALSE,0.40,0.60,0.60,0.060,0.60,0.060];
  CONST zonedata zB0_41 := [FALSE,0.41,0.61,0.61,0.061,0.61,0.061];
  CONST zonedata zB0_43 := [FALSE,0.43,0.65,0.65,0.065,0.65,0.065];
  CONST zonedata zB0_44 := [FALSE,0.44,0.66,0.66,0.066,0.66,0.066];
  CONST zonedata zB0_45 := [FALSE,0.45,0.68,0.68,0.068,0.68,0.068];
  CONST zonedata zB0_46 := [FALSE,0.46,0.69,0.69,0.069,0.69,0.069];
  CONST zonedata zB0_47 := [FALSE,0.47,0.70,0.70,0.070,0.70,0.070];
  CONST zonedata zB0_5 := [FALSE,0.50,0.75,0.75,0.075,0.75,0.075];
  CONST zonedata zB0_53 := [FALSE,0.53,0.80,0.80,0.080,0.80,0.080];
  CONST zonedata zB0_54 := [FALSE,0.54,0.81,0.81,0.081,0.81,0.081];
  CONST zonedata zB0_55 := [FALSE,0.55,0.83,0.83,0.083,0.83,0.083];
  CONST zonedata zB0_56 := [FALSE,0.56,0.84,0.84,0.084,0.84,0.084];
  CONST zonedata zB0_57 := [FALSE,0.57,0.85,0.85,0.085,0.85,0.085];
  CONST zonedata zB0_69 := [FALSE,0.69,1.03,1.03,0.103,1.03,0.103];
  CONST zonedata zB0_71 := [FALSE,0.71,1.06,1.06,0.106,1.06,0.106];
  CONST zonedata zB0_72 := [FALSE,0.72,1.08,1.08,0.108,1.08,0.108];
  CONST zonedata zB0_76 := [FALSE,0.76,1.14,1.14,0.114,1.14,0.114];
  CONST zonedata zB0_78 := [FALSE,0.78,1.17,1.17,0.117,1.17,0.117];
  CONST zonedata zB0_97 := [FALSE,0.97,1.46,1.46,0.145,1.46,0.145];
  CONST zonedata zB0_99 := [FALSE,0.99,1.48,1.48,0.148,1.48,0.148];
  ! the configuration the program starts from, and resumes from
  CONST jointtarget jHome := [[0.0000,28.0913,21.8724,0.0000,40.0363,0.0000],[9E9,9E9,9E9,9E9,9E9,9E9]];
  ! Resume: nLastStroke counts the strokes painted to the end. Start main again to continue after it (from jHome, re-dipping first); set it to 0 to start over.
  PERS num nLastStroke := 0;
  VAR bool bResume := FALSE;
  PROC main()
    ! configuration monitoring: the controller keeps the planned configurations
    ConfL \On;
    ConfJ \On;
    bResume := nLastStroke > 0;
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
    Part001;
    ! after the last stroke
    IF bResume THEN
      ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
    ELSE
      MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
    ENDIF
    Wash;
    MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
    Dry;
    MoveAbsJ [[0.0000,28.0913,21.8724,0.0000,40.0363,0.0000],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
    nLastStroke := 0;
  ENDPROC
  PROC ResumeAt(jointtarget jEntry)
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
    MoveAbsJ jEntry, vResumeJ, fine, tBrush;
    bResume := FALSE;
  ENDPROC
  PROC GoEntry(robtarget pEntry, num nLift)
    MoveJ Offs(pEntry,0,0,nLift), vResumeJ, fine, tBrush \WObj:=wCanvas;
    MoveL pEntry, vResumeL, fine, tBrush \WObj:=wCanvas;
    bResume := FALSE;
  ENDPROC
  PROC Dip_grey90()
    MoveL [[-14.700,419.700,25.000],[0.00000000,0.36550503,-0.93080936,0.00000000],[1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[-14.700,419.700,24.000],[0.00000000,0.36550503,-0.93080936,0.00000000],[1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[-14.700,419.700,13.000],[0.00000000,0.36550503,-0.93080936,0.00000000],[1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, fine, tBrush \WObj:=wobj0;
    WaitTime \InPos, 0.300;
    MoveL [[-14.700,419.700,24.000],[0.00000000,0.36550503,-0.93080936,0.00000000],[1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[-14.700,419.700,25.000],[0.00000000,0.36550503,-0.93080936,0.00000000],[1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[-14.700,419.700,64.000],[0.00000000,0.36550503,-0.93080936,0.00000000],[1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Wipe_grey90()
    MoveL [[3.077,400.555,49.486],[0.00000000,0.36550503,-0.93080936,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[3.672,399.914,49.000],[0.00000000,0.36550503,-0.93080936,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, fine, tBrush \WObj:=wobj0;
    MoveL [[3.672,399.914,41.000],[0.00000000,0.36550503,-0.93080936,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[-5.854,410.173,41.000],[0.00000000,0.36550503,-0.93080936,0.00000000],[1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[-8.931,413.487,49.000],[0.00000000,0.36550503,-0.93080936,0.00000000],[1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[-9.266,413.848,49.871],[0.00000000,0.36550503,-0.93080936,0.00000000],[1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[-14.700,419.700,64.000],[0.00000000,0.36550503,-0.93080936,0.00000000],[1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Wash()
    MoveL [[270.000,-321.700,25.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[270.000,-321.700,24.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[270.000,-321.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[280.000,-321.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[279.659,-319.112,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[278.660,-316.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[277.071,-314.629,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[275.000,-313.040,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[272.588,-312.041,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[270.000,-311.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[267.412,-312.041,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[265.000,-313.040,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[262.929,-314.629,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[261.340,-316.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[260.341,-319.112,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[260.000,-321.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[260.341,-324.288,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[261.340,-326.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[262.929,-328.771,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[265.000,-330.360,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[267.412,-331.359,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[270.000,-331.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[272.588,-331.359,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[275.000,-330.360,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[277.071,-328.771,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[278.660,-326.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[279.659,-324.288,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[280.000,-321.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[279.659,-319.112,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[278.660,-316.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[277.071,-314.629,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[275.000,-313.040,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[272.588,-312.041,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[270.000,-311.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[267.412,-312.041,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[265.000,-313.040,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[262.929,-314.629,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[261.340,-316.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[260.341,-319.112,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[260.000,-321.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[260.341,-324.288,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[261.340,-326.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[262.929,-328.771,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[265.000,-330.360,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[267.412,-331.359,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[270.000,-331.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[272.588,-331.359,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[275.000,-330.360,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[277.071,-328.771,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[278.660,-326.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[279.659,-324.288,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, z1, tBrush \WObj:=wobj0;
    MoveL [[280.000,-321.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[270.000,-321.700,11.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[270.000,-321.700,24.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[270.000,-321.700,25.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[270.000,-321.700,84.000],[0.00000000,0.15709138,0.98758407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Dry()
    MoveL [[145.300,-389.400,38.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[145.300,-389.400,36.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[145.300,-389.400,35.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[145.300,-389.400,26.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[145.300,-389.400,35.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[145.300,-389.400,36.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[145.300,-389.400,38.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v2, fine, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,38.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,36.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,35.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,26.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,35.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,36.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,38.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v2, fine, tBrush \WObj:=wobj0;
    MoveL [[169.300,-389.400,38.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[169.300,-389.400,36.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[169.300,-389.400,35.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[169.300,-389.400,26.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[169.300,-389.400,35.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[169.300,-389.400,36.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[169.300,-389.400,38.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry_v2, fine, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,50.000],[0.00000000,0.25213724,0.96769149,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Dip_grey70()
    MoveL [[62.100,415.400,25.000],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[62.100,415.400,24.000],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[62.100,415.400,13.000],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, fine, tBrush \WObj:=wobj0;
    WaitTime \InPos, 0.300;
    MoveL [[62.100,415.400,24.000],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[62.100,415.400,25.000],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[62.100,415.400,64.000],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Wipe_grey70()
    MoveL [[77.819,394.532,49.486],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[78.345,393.834,49.000],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, fine, tBrush \WObj:=wobj0;
    MoveL [[78.345,393.834,41.000],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[69.922,405.016,41.000],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[67.201,408.628,49.000],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[66.905,409.021,49.871],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[62.100,415.400,64.000],[0.00000000,0.31721265,-0.94835443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Redip_grey70()
    ! resume: dip in grey70 from jHome, as the program's first dip there
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
    MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,44.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vResumeJ, fine, tBrush;
    Dip_grey70;
    Wipe_grey70;
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
  ENDPROC
  PROC Dip_grey50()
    MoveL [[136.700,397.100,25.000],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[136.700,397.100,24.000],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[136.700,397.100,13.000],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, fine, tBrush \WObj:=wobj0;
    WaitTime \InPos, 0.300;
    MoveL [[136.700,397.100,24.000],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[136.700,397.100,25.000],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[136.700,397.100,64.000],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Wipe_grey50()
    MoveL [[150.143,374.698,49.486],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[150.593,373.949,49.000],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, fine, tBrush \WObj:=wobj0;
    MoveL [[150.593,373.949,41.000],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[143.389,385.953,41.000],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[141.063,389.830,49.000],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[140.809,390.252,49.871],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[136.700,397.100,64.000],[0.00000000,0.96370504,0.26696927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Dip_grey30()
    MoveL [[206.800,365.500,25.000],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[206.800,365.500,24.000],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[206.800,365.500,13.000],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, fine, tBrush \WObj:=wobj0;
    WaitTime \InPos, 0.300;
    MoveL [[206.800,365.500,24.000],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[206.800,365.500,25.000],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[206.800,365.500,64.000],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Wipe_grey30()
    MoveL [[217.722,341.767,49.486],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[218.087,340.973,49.000],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, fine, tBrush \WObj:=wobj0;
    MoveL [[218.087,340.973,41.000],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[212.235,353.690,41.000],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[210.344,357.798,49.000],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[210.139,358.245,49.871],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[206.800,365.500,64.000],[0.00000000,0.97683785,0.21398085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Redip_grey30()
    ! resume: dip in grey30 from jHome, as the program's first dip there
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
    MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vResumeJ, fine, tBrush;
    Dip_grey30;
    Wipe_grey30;
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
  ENDPROC
  PROC Dip_grey10()
    MoveL [[270.000,321.700,25.000],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[270.000,321.700,24.000],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[270.000,321.700,13.000],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, fine, tBrush \WObj:=wobj0;
    WaitTime \InPos, 0.300;
    MoveL [[270.000,321.700,24.000],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[270.000,321.700,25.000],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[270.000,321.700,64.000],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Wipe_grey10()
    MoveL [[278.106,296.864,49.486],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[278.378,296.033,49.000],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, fine, tBrush \WObj:=wobj0;
    MoveL [[278.378,296.033,41.000],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[274.034,309.342,41.000],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[272.631,313.640,49.000],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[272.478,314.108,49.871],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[270.000,321.700,64.000],[0.00000000,0.15709138,-0.98758407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Redip_grey10()
    ! resume: dip in grey10 from jHome, as the program's first dip there
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
    MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vResumeJ, fine, tBrush;
    Dip_grey10;
    Wipe_grey10;
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
  ENDPROC
  PROC Part001()
    ! stroke 1: source stroke 1, grey90
    IF nLastStroke < 1 THEN
      IF bResume THEN
        ResumeAt [[92.0060,48.8398,9.8667,0.0000,31.2935,49.1286],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[92.0060,48.8398,9.8667,0.0000,31.2935,49.1286],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey90;
      Wipe_grey90;
      MoveAbsJ [[5.0662,16.6106,44.8145,0.0000,28.5749,5.0662],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_1;
      nLastStroke := 1;
    ENDIF
    ! stroke 2: source stroke 0, grey90
    IF nLastStroke < 2 THEN
      IF bResume THEN
        ResumeAt [[92.0060,48.8398,9.8667,0.0000,31.2935,49.1286],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[92.0060,35.9488,9.6034,0.0000,44.4478,49.1286],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[92.0060,48.8398,9.8667,0.0000,31.2935,49.1286],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey90;
      Wipe_grey90;
      MoveAbsJ [[92.0060,35.9488,9.6034,0.0000,44.4478,49.1286],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-22.8623,17.8885,43.0422,0.0000,29.0693,-22.8623],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_2;
      nLastStroke := 2;
    ENDIF
    ! stroke 3: source stroke 0, grey90
    IF nLastStroke < 3 THEN
      IF bResume THEN
        ResumeAt [[92.0060,48.8398,9.8667,0.0000,31.2935,49.1286],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[92.0060,48.8398,9.8667,0.0000,31.2935,49.1286],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey90;
      Wipe_grey90;
      MoveAbsJ [[0.0000,14.0800,48.2309,0.0000,27.6891,0.0000],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_3;
      nLastStroke := 3;
    ENDIF
    ! stroke 4: source stroke 2, grey70
    IF nLastStroke < 4 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,44.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,44.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[15.8192,21.3011,38.1642,0.0000,30.5347,-120.8274],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_4;
      nLastStroke := 4;
    ENDIF
    ! stroke 5: source stroke 3, grey70
    IF nLastStroke < 5 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[140.000,222.000,15.000],[0.00000000,0.85989887,-0.51046443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.0885,15.8288,45.8835,0.0000,28.2877,154.4780],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_5;
      nLastStroke := 5;
    ENDIF
    ! stroke 6: source stroke 4, grey50
    IF nLastStroke < 6 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[16.2684,43.5017,2.5493,0.0000,43.9491,220.8109],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_6;
      nLastStroke := 6;
    ENDIF
    ! stroke 7: source stroke 4, grey50
    IF nLastStroke < 7 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.0000,35.2439,16.4305,0.0000,38.3256,178.4725],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_7;
      nLastStroke := 7;
    ENDIF
    ! stroke 8: source stroke 5, grey50
    IF nLastStroke < 8 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-15.7792,45.9807,-1.7240,0.0000,45.7432,141.9580],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_8;
      nLastStroke := 8;
    ENDIF
    ! stroke 9: source stroke 5, grey50
    IF nLastStroke < 9 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.0000,38.1155,11.6714,0.0000,40.2131,180.0000],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_9;
      nLastStroke := 9;
    ENDIF
    ! stroke 10: source stroke 6, grey50
    IF nLastStroke < 10 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[14.6438,52.9114,-13.8768,0.0000,50.9653,155.7014],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_10;
      nLastStroke := 10;
    ENDIF
    ! stroke 11: source stroke 6, grey50
    IF nLastStroke < 11 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,220.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.0000,49.5968,-8.0295,0.0000,48.4328,141.0576],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_11;
      nLastStroke := 11;
    ENDIF
    ! stroke 12: source stroke 11, grey30
    IF nLastStroke < 12 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-12.5933,50.3183,-9.2972,0.0000,48.9789,5.8416],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_12;
      nLastStroke := 12;
    ENDIF
    ! stroke 13: source stroke 12, grey30
    IF nLastStroke < 13 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[40.000,30.000,15.000],[0.00000000,0.77766609,0.62867755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.2512,49.5217,-7.8979,0.0000,48.3762,1.8436],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_13;
      nLastStroke := 13;
    ENDIF
    ! stroke 14: source stroke 7, grey30
    IF nLastStroke < 14 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[60.000,138.000,15.000],[0.00000000,0.98306230,0.18327171,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.1794,30.3012,24.4212,0.0000,35.2776,58.6998],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_14;
      nLastStroke := 14;
    ENDIF
    ! stroke 15: source stroke 8, grey30
    IF nLastStroke < 15 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[128.000,110.000,15.000],[0.00000000,0.70710678,0.70710678,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.4407,33.9233,18.5917,0.0000,37.4850,0.4407],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_15;
      nLastStroke := 15;
    ENDIF
    ! stroke 16: source stroke 9, grey30
    IF nLastStroke < 16 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[184.000,104.000,15.000],[0.00000000,0.98602657,-0.16658811,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[8.4742,35.6383,15.7816,0.0000,38.5801,117.6532],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_16;
      nLastStroke := 16;
    ENDIF
    ! stroke 17: source stroke 10, grey30
    IF nLastStroke < 17 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[210.000,114.000,15.000],[0.00000000,0.72962766,-0.68384463,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.4187,34.7876,17.1792,0.0000,38.0331,188.7084],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_17;
      nLastStroke := 17;
    ENDIF
    ! stroke 18: source stroke 16, grey10
    IF nLastStroke < 18 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[10.6197,36.7423,13.9571,0.0000,39.3007,29.5291],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_18;
      nLastStroke := 18;
    ENDIF
    ! stroke 19: source stroke 14, grey10
    IF nLastStroke < 19 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[120.000,82.000,15.000],[0.00000000,0.70710678,0.70710678,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.6853,38.6162,10.8337,0.0000,40.5501,-0.6853],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_19;
      nLastStroke := 19;
    ENDIF
    ! stroke 20: source stroke 13, grey10
    IF nLastStroke < 20 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-7.4606,39.5704,9.2310,0.0000,41.1986,11.4489],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_20;
      nLastStroke := 20;
    ENDIF
    ! stroke 21: source stroke 15, grey10
    IF nLastStroke < 21 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[135.000,158.000,15.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.6748,26.1766,30.8632,0.0000,32.9603,200.5843],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_21;
      nLastStroke := 21;
    ENDIF
  ENDPROC
  PROC Stroke_1()
    MoveL [[150.000,218.000,6.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.000,218.000,5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.000,218.000,0.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.000,218.000,-5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.000,218.000,-5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.000,218.000,0.000],[0.00000000,0.70710677,0.70710679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[12.000,218.000,5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.000,218.000,6.000],[0.00000000,0.70710677,0.70710679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.000,218.000,15.000],[0.00000000,0.70710677,0.70710679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_2()
    MoveL [[12.000,232.000,6.000],[0.00000000,0.70710677,0.70710679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.000,232.000,5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.000,232.000,0.000],[0.00000000,0.70710677,0.70710679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.000,232.000,-5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.000,232.000,-5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.000,232.000,0.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.000,232.000,5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,232.000,6.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,232.000,15.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_3()
    MoveL [[125.000,232.000,6.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,232.000,5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,232.000,0.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.000,232.000,-5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.000,232.000,-5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.000,232.000,0.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[238.000,232.000,5.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.000,232.000,6.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.000,232.000,15.000],[0.00000000,0.70710677,0.70710679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_4()
    MoveL [[210.000,200.000,6.000],[0.00000000,0.39591863,-0.91828560,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.000,200.000,5.000],[0.00000000,0.39591863,-0.91828560,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.000,200.000,0.000],[0.00000000,0.39591863,-0.91828560,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.228,193.902,-4.186],[0.00000000,0.39591863,-0.91828560,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.959,193.310,-4.593],[0.00000000,0.37461969,-0.92717856,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.690,192.717,-5.000],[0.00000000,0.35312118,-0.93557759,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[206.478,192.252,-5.000],[0.00000000,0.33613587,-0.94181350,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[206.267,191.788,-5.000],[0.00000000,0.31904052,-0.94774107,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[206.056,191.323,-5.000],[0.00000000,0.30184072,-0.95335837,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[205.845,190.859,-5.000],[0.00000000,0.28454210,-0.95866354,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[205.634,190.394,-5.000],[0.00000000,0.26715033,-0.96365487,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[205.422,189.929,-5.000],[0.00000000,0.24967109,-0.96833070,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[205.211,189.465,-5.000],[0.00000000,0.23211011,-0.97268952,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[205.000,189.000,-5.000],[0.00000000,0.21447315,-0.97672989,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[204.375,188.750,-5.000],[0.00000000,0.19110517,-0.98156957,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[203.750,188.500,-5.000],[0.00000000,0.16762836,-0.98585026,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[203.125,188.250,-5.000],[0.00000000,0.14405608,-0.98956953,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[202.500,188.000,-5.000],[0.00000000,0.12040177,-0.99272525,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[201.875,187.750,-5.000],[0.00000000,0.09667889,-0.99531562,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[201.250,187.500,-5.000],[0.00000000,0.07290096,-0.99733919,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[200.625,187.250,-5.000],[0.00000000,0.04908150,-0.99879478,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[200.000,187.000,-5.000],[0.00000000,0.02523410,-0.99968157,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[199.375,186.750,-5.000],[0.00000000,0.00145513,-0.99999894,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[198.750,186.500,-5.000],[0.00000000,0.02232466,0.99975077,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[198.125,186.250,-5.000],[0.00000000,0.04609183,0.99893721,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[197.500,186.000,-5.000],[0.00000000,0.06983293,0.99755870,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[196.875,185.750,-5.000],[0.00000000,0.09353454,0.99561604,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[196.250,185.500,-5.000],[0.00000000,0.11718325,0.99311031,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[195.625,185.250,-5.000],[0.00000000,0.14076569,0.99004294,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[195.000,185.000,-5.000],[0.00000000,0.16426852,0.98641566,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[194.375,185.250,-5.000],[0.00000000,0.18767845,0.98223052,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[193.750,185.500,-5.000],[0.00000000,0.21098224,0.97748990,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[193.125,185.750,-5.000],[0.00000000,0.23416671,0.97219646,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[192.500,186.000,-5.000],[0.00000000,0.25721875,0.96635321,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[191.875,186.250,-5.000],[0.00000000,0.28012532,0.95996344,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[191.250,186.500,-5.000],[0.00000000,0.30287347,0.95303078,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[190.625,186.750,-5.000],[0.00000000,0.32545033,0.94555914,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[190.000,187.000,-5.000],[0.00000000,0.34784314,0.93755275,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[189.375,187.250,-5.000],[0.00000000,0.37011615,0.92898549,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[188.750,187.500,-5.000],[0.00000000,0.39217839,0.91988918,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[188.125,187.750,-5.000],[0.00000000,0.41401729,0.91026902,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[187.500,188.000,-5.000],[0.00000000,0.43562041,0.90013047,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[186.875,188.250,-5.000],[0.00000000,0.45697545,0.88947931,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[186.250,188.500,-5.000],[0.00000000,0.47807025,0.87832160,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[185.625,188.750,-5.000],[0.00000000,0.49889280,0.86666370,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[185.000,189.000,-5.000],[0.00000000,0.51943123,0.85451226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[184.721,189.613,-5.000],[0.00000000,0.53967386,0.84187417,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[184.443,190.226,-5.000],[0.00000000,0.55960915,0.82875666,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[184.164,190.838,-5.000],[0.00000000,0.57922575,0.81516718,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[183.886,191.451,-5.000],[0.00000000,0.59851249,0.80111347,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[183.607,192.064,-5.000],[0.00000000,0.61745839,0.78660354,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[183.329,192.677,-5.000],[0.00000000,0.63605265,0.77164566,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[183.050,193.290,-5.000],[0.00000000,0.65428470,0.75624833,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[182.772,193.902,-5.000],[0.00000000,0.67214413,0.74042033,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[182.483,194.538,-5.000],[0.00000000,0.67214413,0.74042033,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[182.328,194.879,-5.000],[0.00000000,0.68195547,0.73139370,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[182.172,195.221,-5.000],[0.00000000,0.69164559,0.72223706,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[182.017,195.562,-5.000],[0.00000000,0.70121279,0.71295205,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.862,195.903,-5.000],[0.00000000,0.71065534,0.70354032,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.707,196.245,-5.000],[0.00000000,0.71997158,0.69400354,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.552,196.586,-5.000],[0.00000000,0.72915985,0.68434341,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.397,196.928,-5.000],[0.00000000,0.73821852,0.67456164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.241,197.269,-5.000],[0.00000000,0.74714598,0.66465998,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.086,197.610,-5.000],[0.00000000,0.75594064,0.65464017,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.931,197.952,-5.000],[0.00000000,0.76460093,0.64450401,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.776,198.293,-5.000],[0.00000000,0.77312532,0.63425329,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.621,198.634,-5.000],[0.00000000,0.78151230,0.62388983,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.466,198.976,-5.000],[0.00000000,0.78976037,0.61341549,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.310,199.317,-5.000],[0.00000000,0.79786806,0.60283212,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.155,199.659,-5.000],[0.00000000,0.80583394,0.59214159,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.000,200.000,-5.000],[0.00000000,0.81365658,0.58134582,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.155,200.341,-5.000],[0.00000000,0.82133461,0.57044672,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.310,200.683,-5.000],[0.00000000,0.82886665,0.55944622,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.466,201.024,-5.000],[0.00000000,0.83625136,0.54834629,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.621,201.366,-5.000],[0.00000000,0.84348744,0.53714890,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.776,201.707,-5.000],[0.00000000,0.85057360,0.52585602,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[180.931,202.048,-5.000],[0.00000000,0.85750857,0.51446969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.086,202.390,-5.000],[0.00000000,0.86429112,0.50299191,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.241,202.731,-5.000],[0.00000000,0.87092005,0.49142472,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.397,203.072,-5.000],[0.00000000,0.87739419,0.47977019,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.552,203.414,-5.000],[0.00000000,0.88371237,0.46803039,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.707,203.755,-5.000],[0.00000000,0.88987348,0.45620739,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[181.862,204.097,-5.000],[0.00000000,0.89587643,0.44430331,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[182.017,204.438,-5.000],[0.00000000,0.90172013,0.43232025,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[182.172,204.779,-5.000],[0.00000000,0.90740357,0.42026036,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[182.328,205.121,-5.000],[0.00000000,0.91292572,0.40812576,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[182.483,205.462,-5.000],[0.00000000,0.91828560,0.39591863,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[182.772,206.098,-5.000],[0.00000000,0.91828560,0.39591863,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[183.050,206.710,-5.000],[0.00000000,0.92747161,0.37389359,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[183.329,207.323,-5.000],[0.00000000,0.93612944,0.35165563,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[183.607,207.936,-5.000],[0.00000000,0.94425415,0.32921740,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[183.886,208.549,-5.000],[0.00000000,0.95184113,0.30659169,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[184.164,209.162,-5.000],[0.00000000,0.95888605,0.28379138,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[184.443,209.774,-5.000],[0.00000000,0.96538490,0.26082945,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[184.721,210.387,-5.000],[0.00000000,0.97133397,0.23771899,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[185.000,211.000,-5.000],[0.00000000,0.97672989,0.21447315,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[185.625,211.250,-5.000],[0.00000000,0.98156957,0.19110517,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[186.250,211.500,-5.000],[0.00000000,0.98585026,0.16762836,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[186.875,211.750,-5.000],[0.00000000,0.98956953,0.14405608,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[187.500,212.000,-5.000],[0.00000000,0.99272525,0.12040177,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[188.125,212.250,-5.000],[0.00000000,0.99531562,0.09667889,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[188.750,212.500,-5.000],[0.00000000,0.99733919,0.07290096,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[189.375,212.750,-5.000],[0.00000000,0.99879478,0.04908150,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[190.000,213.000,-5.000],[0.00000000,0.99968157,0.02523410,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[190.625,213.250,-5.000],[0.00000000,0.99999894,0.00145513,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[191.250,213.500,-5.000],[0.00000000,0.99975077,-0.02232466,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[191.875,213.750,-5.000],[0.00000000,0.99893721,-0.04609183,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[192.500,214.000,-5.000],[0.00000000,0.99755870,-0.06983293,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[193.125,214.250,-5.000],[0.00000000,0.99561604,-0.09353454,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[193.750,214.500,-5.000],[0.00000000,0.99311031,-0.11718325,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[194.375,214.750,-5.000],[0.00000000,0.99004294,-0.14076569,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[195.000,215.000,-5.000],[0.00000000,0.98641566,-0.16426852,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[195.625,214.750,-5.000],[0.00000000,0.98223052,-0.18767845,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[196.250,214.500,-5.000],[0.00000000,0.97748990,-0.21098224,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[196.875,214.250,-5.000],[0.00000000,0.97219646,-0.23416671,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[197.500,214.000,-5.000],[0.00000000,0.96635321,-0.25721875,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[198.125,213.750,-5.000],[0.00000000,0.95996344,-0.28012532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[198.750,213.500,-5.000],[0.00000000,0.95303078,-0.30287347,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[199.375,213.250,-5.000],[0.00000000,0.94555914,-0.32545033,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[200.000,213.000,-5.000],[0.00000000,0.93755275,-0.34784314,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[200.625,212.750,-5.000],[0.00000000,0.92898549,-0.37011615,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[201.250,212.500,-5.000],[0.00000000,0.91988918,-0.39217839,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[201.875,212.250,-5.000],[0.00000000,0.91026902,-0.41401729,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[202.500,212.000,-5.000],[0.00000000,0.90013047,-0.43562041,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[203.125,211.750,-5.000],[0.00000000,0.88947931,-0.45697545,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[203.750,211.500,-5.000],[0.00000000,0.87832160,-0.47807025,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[204.375,211.250,-5.000],[0.00000000,0.86666370,-0.49889280,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[205.000,211.000,-5.000],[0.00000000,0.85451226,-0.51943123,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[205.211,210.535,-5.000],[0.00000000,0.84497426,-0.53480698,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[205.422,210.071,-5.000],[0.00000000,0.83515962,-0.55000764,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[205.634,209.606,-5.000],[0.00000000,0.82507157,-0.56502824,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[205.845,209.141,-5.000],[0.00000000,0.81471339,-0.57986385,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[206.056,208.677,-5.000],[0.00000000,0.80408849,-0.59450962,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[206.267,208.212,-5.000],[0.00000000,0.79320035,-0.60896076,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[206.478,207.748,-5.000],[0.00000000,0.78205252,-0.62321253,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[206.690,207.283,-5.000],[0.00000000,0.77064865,-0.63726027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[206.959,206.690,-4.593],[0.00000000,0.75573579,-0.65487664,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.228,206.098,-4.186],[0.00000000,0.74042033,-0.67214413,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[210.000,200.000,0.000],[0.00000000,0.74042033,-0.67214413,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.000,200.000,5.000],[0.00000000,0.74042033,-0.67214413,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.000,200.000,6.000],[0.00000000,0.74042033,-0.67214413,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.000,200.000,15.000],[0.00000000,0.74042033,-0.67214413,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_5()
    MoveL [[140.000,222.000,6.000],[0.00000000,0.85989887,-0.51046443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.000,222.000,5.000],[0.00000000,0.85989887,-0.51046443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.000,222.000,0.000],[0.00000000,0.85989887,-0.51046443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[141.244,219.577,-1.702],[0.00000000,0.84653950,-0.53232591,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[141.799,218.382,-2.526],[0.00000000,0.83737026,-0.54663612,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[142.309,217.198,-3.332],[0.00000000,0.82678228,-0.56252206,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[142.805,215.943,-4.175],[0.00000000,0.81472761,-0.57984388,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[143.249,214.700,-5.000],[0.00000000,0.80187699,-0.59748916,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[143.595,213.629,-5.000],[0.00000000,0.79001767,-0.61308408,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[143.901,212.568,-5.000],[0.00000000,0.77750225,-0.62888015,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[144.188,211.438,-5.000],[0.00000000,0.76329702,-0.64604773,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[144.429,210.318,-5.000],[0.00000000,0.74828789,-0.66337413,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[144.626,209.209,-5.000],[0.00000000,0.73245899,-0.68081115,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[144.778,208.111,-5.000],[0.00000000,0.71580169,-0.69830361,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[144.885,207.024,-5.000],[0.00000000,0.69831589,-0.71578972,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[144.948,205.948,-5.000],[0.00000000,0.68001123,-0.73320170,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[144.965,204.882,-5.000],[0.00000000,0.66090814,-0.75046681,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[144.938,203.827,-5.000],[0.00000000,0.64103857,-0.76750867,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[144.908,203.304,-5.000],[0.00000000,0.63082957,-0.77592143,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[144.867,202.783,-5.000],[0.00000000,0.62044629,-0.78424894,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[144.814,202.265,-5.000],[0.00000000,0.60989603,-0.79248144,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[144.750,201.750,-5.000],[0.00000000,0.59918681,-0.80060925,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[144.675,201.237,-5.000],[0.00000000,0.58832729,-0.80862290,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[144.589,200.728,-5.000],[0.00000000,0.57732677,-0.81651320,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[144.491,200.220,-5.000],[0.00000000,0.56619511,-0.82427125,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[144.383,199.716,-5.000],[0.00000000,0.55494271,-0.83188857,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[144.263,199.214,-5.000],[0.00000000,0.54358043,-0.83935709,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[144.132,198.715,-5.000],[0.00000000,0.53211951,-0.84666926,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[143.990,198.219,-5.000],[0.00000000,0.52057151,-0.85381807,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[143.836,197.725,-5.000],[0.00000000,0.50894826,-0.86079711,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[143.672,197.234,-5.000],[0.00000000,0.49726172,-0.86760059,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[143.496,196.746,-5.000],[0.00000000,0.48552397,-0.87422336,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[143.309,196.261,-5.000],[0.00000000,0.47374707,-0.88066095,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[143.111,195.778,-5.000],[0.00000000,0.46194304,-0.88690959,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[142.902,195.298,-5.000],[0.00000000,0.45012374,-0.89296619,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[142.681,194.820,-5.000],[0.00000000,0.43830081,-0.89882835,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[142.207,193.873,-5.000],[0.00000000,0.41468922,-0.90996311,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[141.688,192.937,-5.000],[0.00000000,0.39119480,-0.92030790,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[141.123,192.012,-5.000],[0.00000000,0.36789700,-0.92986655,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[140.758,191.454,-5.000],[0.00000000,0.35383562,-0.93530762,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[140.376,190.900,-5.000],[0.00000000,0.33988819,-0.94046585,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[139.919,190.272,-4.515],[0.00000000,0.32411599,-0.94601735,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[139.441,189.649,-4.024],[0.00000000,0.30852705,-0.95121557,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[138.941,189.032,-3.527],[0.00000000,0.29313666,-0.95607055,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[138.420,188.420,-3.025],[0.00000000,0.27795798,-0.96059323,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[137.632,187.549,-2.291],[0.00000000,0.25652656,-0.96653718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[136.799,186.688,-1.542],[0.00000000,0.23558094,-0.97185473,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[135.922,185.839,-0.779],[0.00000000,0.21513901,-0.97658344,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[135.000,185.000,0.000],[0.00000000,0.19521167,-0.98076113,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.000,185.000,5.000],[0.00000000,0.19521167,-0.98076113,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.000,185.000,6.000],[0.00000000,0.19521167,-0.98076113,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.000,185.000,15.000],[0.00000000,0.19521167,-0.98076113,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_6()
    MoveL [[249.900,72.000,6.000],[0.00000000,0.54066300,-0.84123928,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,72.000,5.000],[0.00000000,0.54066300,-0.84123928,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,72.000,0.000],[0.00000000,0.54066300,-0.84123928,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[242.623,75.323,-5.000],[0.00000000,0.54596210,-0.83780988,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.111,78.296,-5.000],[0.00000000,0.55068529,-0.83471295,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.222,83.852,-5.000],[0.00000000,0.57027948,-0.82145074,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.333,88.667,-5.000],[0.00000000,0.58966200,-0.80765013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.444,92.741,-5.000],[0.00000000,0.60930165,-0.79293852,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.556,96.074,-5.000],[0.00000000,0.62908553,-0.77733609,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.667,98.667,-5.000],[0.00000000,0.64888992,-0.76088230,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.725,99.726,-5.000],[0.00000000,0.65872464,-0.75238411,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.778,100.519,-5.000],[0.00000000,0.66858385,-0.74363676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.797,100.997,-5.000],[0.00000000,0.67832691,-0.73476023,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[144.870,101.151,-5.000],[0.00000000,0.67832691,-0.73476023,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[138.889,101.630,-5.000],[0.00000000,0.68803343,-0.72567899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.997,101.787,-5.000],[0.00000000,0.69744984,-0.71663360,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[132.891,101.790,-4.934],[0.00000000,0.69761839,-0.71646953,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[125.000,102.000,0.000],[0.00000000,0.69761839,-0.71646953,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.000,102.000,5.000],[0.00000000,0.69761839,-0.71646953,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,102.000,6.000],[0.00000000,0.69761839,-0.71646953,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,102.000,15.000],[0.00000000,0.69761839,-0.71646953,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_7()
    MoveL [[125.000,102.000,6.000],[0.00000000,0.71646954,-0.69761837,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,102.000,5.000],[0.00000000,0.71646954,-0.69761837,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,102.000,0.000],[0.00000000,0.71646954,-0.69761837,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[117.109,101.790,-4.934],[0.00000000,0.71646954,-0.69761837,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[117.003,101.787,-5.000],[0.00000000,0.71663362,-0.69744983,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[111.111,101.630,-5.000],[0.00000000,0.72567901,-0.68803342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.130,101.151,-5.000],[0.00000000,0.73476025,-0.67832689,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[103.203,100.997,-5.000],[0.00000000,0.73476025,-0.67832689,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[97.222,100.519,-5.000],[0.00000000,0.74363678,-0.66858383,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.275,99.726,-5.000],[0.00000000,0.75238413,-0.65872462,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.333,98.667,-5.000],[0.00000000,0.76088231,-0.64888990,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.444,96.074,-5.000],[0.00000000,0.77733611,-0.62908551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.556,92.741,-5.000],[0.00000000,0.79293854,-0.60930163,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.667,88.667,-5.000],[0.00000000,0.80765014,-0.58966198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.778,83.852,-5.000],[0.00000000,0.82145076,-0.57027946,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.889,78.296,-5.000],[0.00000000,0.83471296,-0.55068527,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.377,75.323,-5.000],[0.00000000,0.83780989,-0.54596208,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,72.000,0.000],[0.00000000,0.84123929,-0.54066297,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,72.000,5.000],[0.00000000,0.84123929,-0.54066297,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,72.000,6.000],[0.00000000,0.84123929,-0.54066297,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,72.000,15.000],[0.00000000,0.84123929,-0.54066297,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_8()
    MoveL [[0.100,58.000,6.000],[0.00000000,0.83031791,-0.55729002,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,58.000,5.000],[0.00000000,0.83031791,-0.55729002,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,58.000,0.000],[0.00000000,0.83031791,-0.55729002,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[7.504,61.031,-5.000],[0.00000000,0.82700120,-0.56220016,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.706,63.979,-5.000],[0.00000000,0.82374685,-0.56695778,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.412,69.211,-5.000],[0.00000000,0.81040579,-0.58586897,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.118,73.696,-5.000],[0.00000000,0.79657397,-0.60454108,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.824,77.433,-5.000],[0.00000000,0.78192693,-0.62337010,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.529,80.422,-5.000],[0.00000000,0.76649428,-0.64225113,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.235,82.664,-5.000],[0.00000000,0.75032217,-0.66107235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.941,84.159,-5.000],[0.00000000,0.73347333,-0.67971823,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.001,84.874,-5.000],[0.00000000,0.71680267,-0.69727608,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[117.647,84.907,-4.596],[0.00000000,0.71602626,-0.69807334,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[125.000,84.907,0.000],[0.00000000,0.70710679,-0.70710677,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.000,84.907,5.000],[0.00000000,0.70710679,-0.70710677,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,84.907,6.000],[0.00000000,0.70710679,-0.70710677,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,84.907,15.000],[0.00000000,0.70710679,-0.70710677,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_9()
    MoveL [[125.000,84.907,6.000],[0.00000000,0.70710679,-0.70710677,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,84.907,5.000],[0.00000000,0.70710679,-0.70710677,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,84.907,0.000],[0.00000000,0.70710679,-0.70710677,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.353,84.907,-4.596],[0.00000000,0.69807336,-0.71602624,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[132.999,84.874,-5.000],[0.00000000,0.69727610,-0.71680265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[147.059,84.159,-5.000],[0.00000000,0.67971825,-0.73347331,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.765,82.664,-5.000],[0.00000000,0.66107237,-0.75032215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.471,80.422,-5.000],[0.00000000,0.64225115,-0.76649426,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.176,77.433,-5.000],[0.00000000,0.62337012,-0.78192691,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.882,73.696,-5.000],[0.00000000,0.60454110,-0.79657395,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.588,69.211,-5.000],[0.00000000,0.58586899,-0.81040578,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.294,63.979,-5.000],[0.00000000,0.56695781,-0.82374683,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.496,61.031,-5.000],[0.00000000,0.56220018,-0.82700118,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,58.000,0.000],[0.00000000,0.55729004,-0.83031790,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,58.000,5.000],[0.00000000,0.55729004,-0.83031790,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,58.000,6.000],[0.00000000,0.55729004,-0.83031790,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,58.000,15.000],[0.00000000,0.55729004,-0.83031790,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_10()
    MoveL [[249.900,22.000,6.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,22.000,5.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,22.000,0.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.900,22.000,-5.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.000,22.000,-5.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.000,22.000,0.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.000,22.000,5.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,22.000,6.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,22.000,15.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_11()
    MoveL [[125.000,22.000,6.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,22.000,5.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.000,22.000,0.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[117.000,22.000,-5.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.100,22.000,-5.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,22.000,0.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,22.000,5.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,22.000,6.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,22.000,15.000],[0.00000000,0.90236893,-0.43096441,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_12()
    MoveL [[20.000,30.000,6.000],[0.00000000,0.81124219,0.58471028,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.000,30.000,5.000],[0.00000000,0.81124219,0.58471028,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.000,30.000,0.000],[0.00000000,0.81124219,0.58471028,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.508,31.414,-0.956],[0.00000000,0.82520208,0.56483761,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[20.768,32.057,-1.397],[0.00000000,0.83316148,0.55302980,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[21.031,32.656,-1.814],[0.00000000,0.84187296,0.53967575,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[21.299,33.213,-2.207],[0.00000000,0.85141627,0.52449054,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[21.570,33.727,-2.577],[0.00000000,0.86187091,0.50712773,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[21.846,34.197,-2.924],[0.00000000,0.87330846,0.48716766,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[21.985,34.417,-3.089],[0.00000000,0.87941293,0.47605976,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[22.125,34.625,-3.249],[0.00000000,0.88577931,0.46410668,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[22.266,34.823,-3.403],[0.00000000,0.89240703,0.45123131,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[22.408,35.010,-3.553],[0.00000000,0.89929081,0.43735116,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[22.551,35.186,-3.697],[0.00000000,0.90641935,0.42237893,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[22.695,35.352,-3.837],[0.00000000,0.91377364,0.40622376,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[22.840,35.506,-3.972],[0.00000000,0.92132511,0.38879305,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[22.986,35.650,-4.102],[0.00000000,0.92903366,0.36999522,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[23.133,35.784,-4.228],[0.00000000,0.93684547,0.34974356,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[23.281,35.906,-4.351],[0.00000000,0.94469116,0.32796130,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[23.390,35.989,-4.438],[0.00000000,0.95039168,0.31105571,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[23.499,36.066,-4.523],[0.00000000,0.95602482,0.29328578,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[23.609,36.137,-4.606],[0.00000000,0.96154587,0.27464440,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[23.719,36.203,-4.687],[0.00000000,0.96690546,0.25513493,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[23.830,36.262,-4.767],[0.00000000,0.97205019,0.23477314,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[23.941,36.317,-4.846],[0.00000000,0.97692364,0.21358886,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[24.053,36.365,-4.924],[0.00000000,0.98146773,0.19162748,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[24.165,36.407,-5.000],[0.00000000,0.98562449,0.16895078,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[24.248,36.435,-4.944],[0.00000000,0.98841571,0.15177080,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[24.332,36.460,-4.889],[0.00000000,0.99094344,0.13427990,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[24.416,36.482,-4.833],[0.00000000,0.99318833,0.11652011,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[24.500,36.500,-4.779],[0.00000000,0.99513333,0.09853762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[24.578,36.514,-4.728],[0.00000000,0.99665491,0.08172513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[24.657,36.526,-4.678],[0.00000000,0.99789789,0.06480582,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[24.735,36.535,-4.627],[0.00000000,0.99885583,0.04782284,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[24.814,36.541,-4.577],[0.00000000,0.99952494,0.03082020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[24.894,36.545,-4.526],[0.00000000,0.99990419,0.01384217,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[24.973,36.545,-4.476],[0.00000000,0.99999530,-0.00306744,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.053,36.544,-4.425],[0.00000000,0.99980265,-0.01986591,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.133,36.539,-4.374],[0.00000000,0.99933321,-0.03651217,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.213,36.532,-4.323],[0.00000000,0.99859624,-0.05296738,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.293,36.522,-4.271],[0.00000000,0.99760313,-0.06919540,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.374,36.509,-4.219],[0.00000000,0.99636702,-0.08516315,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.455,36.494,-4.167],[0.00000000,0.99490257,-0.10084088,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.536,36.476,-4.114],[0.00000000,0.99322555,-0.11620241,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.618,36.456,-4.060],[0.00000000,0.99135259,-0.13122517,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.699,36.432,-4.006],[0.00000000,0.98930078,-0.14589023,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.781,36.406,-3.952],[0.00000000,0.98708746,-0.16018224,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.863,36.378,-3.896],[0.00000000,0.98472987,-0.17408931,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[25.946,36.346,-3.840],[0.00000000,0.98224498,-0.18760277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[26.028,36.312,-3.783],[0.00000000,0.97964927,-0.20071701,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[26.111,36.275,-3.726],[0.00000000,0.97695854,-0.21342915,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[26.278,36.194,-3.608],[0.00000000,0.97135135,-0.23764798,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[26.445,36.102,-3.486],[0.00000000,0.96553280,-0.26028140,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[26.614,35.999,-3.360],[0.00000000,0.95959688,-0.28137843,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[26.783,35.885,-3.231],[0.00000000,0.95362192,-0.30100703,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[26.954,35.760,-3.096],[0.00000000,0.94767141,-0.31924740,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[27.125,35.625,-2.957],[0.00000000,0.94179544,-0.33618648,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[27.297,35.479,-2.814],[0.00000000,0.93603241,-0.35191381,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[27.471,35.322,-2.665],[0.00000000,0.93041079,-0.36651844,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[27.645,35.155,-2.511],[0.00000000,0.92495083,-0.38008679,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[27.820,34.977,-2.352],[0.00000000,0.91966611,-0.39270122,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[28.174,34.588,-2.018],[0.00000000,0.90965118,-0.41537300,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[28.531,34.156,-1.661],[0.00000000,0.90038734,-0.43508924,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[28.893,33.682,-1.282],[0.00000000,0.89185557,-0.45232029,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[29.258,33.164,-0.879],[0.00000000,0.88401502,-0.46745850,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[29.627,32.604,-0.451],[0.00000000,0.87681459,-0.48082864,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[30.000,32.000,0.000],[0.00000000,0.87019991,-0.49269881,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[30.000,32.000,5.000],[0.00000000,0.87019991,-0.49269881,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.000,32.000,6.000],[0.00000000,0.87019991,-0.49269881,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.000,32.000,15.000],[0.00000000,0.87019991,-0.49269881,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_13()
    MoveL [[40.000,30.000,6.000],[0.00000000,0.77766609,0.62867755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.000,30.000,5.000],[0.00000000,0.77766609,0.62867755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.000,30.000,0.000],[0.00000000,0.77766609,0.62867755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[40.391,31.652,-1.061],[0.00000000,0.79145995,0.61122103,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[40.598,32.405,-1.549],[0.00000000,0.79941247,0.60078257,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_43, tBrush \WObj:=wCanvas;
    MoveL [[40.812,33.109,-2.009],[0.00000000,0.80819655,0.58891284,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[41.035,33.765,-2.442],[0.00000000,0.81792332,0.57532725,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.266,34.371,-2.848],[0.00000000,0.82871480,0.55967113,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[41.504,34.929,-3.227],[0.00000000,0.84069961,0.54150178,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[41.750,35.438,-3.580],[0.00000000,0.85400320,0.52026776,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[41.876,35.674,-3.747],[0.00000000,0.86118345,0.50829427,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[42.004,35.897,-3.908],[0.00000000,0.86872873,0.49528819,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[42.134,36.109,-4.063],[0.00000000,0.87664278,0.48114180,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[42.266,36.309,-4.213],[0.00000000,0.88492243,0.46573844,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[42.399,36.496,-4.357],[0.00000000,0.89355506,0.44895362,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[42.535,36.671,-4.495],[0.00000000,0.90251564,0.43065708,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[42.673,36.834,-4.628],[0.00000000,0.91176319,0.41071631,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[42.812,36.984,-4.757],[0.00000000,0.92123693,0.38900195,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[42.954,37.123,-4.881],[0.00000000,0.93084702,0.36540912,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[43.026,37.187,-4.941],[0.00000000,0.93567145,0.35287242,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[43.097,37.249,-5.000],[0.00000000,0.94048720,0.33982910,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[43.206,37.336,-5.000],[0.00000000,0.94765882,0.31928477,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[43.317,37.415,-5.000],[0.00000000,0.95469834,0.29757535,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[43.428,37.488,-5.000],[0.00000000,0.96152678,0.27471121,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[43.540,37.554,-5.000],[0.00000000,0.96805810,0.25072599,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[43.653,37.614,-5.000],[0.00000000,0.97420152,0.22567985,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[43.710,37.641,-5.000],[0.00000000,0.97709892,0.21278558,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[43.768,37.666,-5.000],[0.00000000,0.97986488,0.19966178,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[43.825,37.690,-5.000],[0.00000000,0.98248831,0.18632421,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[43.883,37.711,-5.000],[0.00000000,0.98495861,0.17279045,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[43.942,37.732,-5.000],[0.00000000,0.98726573,0.15907979,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[44.000,37.750,-5.000],[0.00000000,0.98940040,0.14521314,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[44.109,37.780,-5.000],[0.00000000,0.99285834,0.11929928,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[44.181,37.796,-4.954],[0.00000000,0.99478266,0.10201691,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[44.253,37.810,-4.908],[0.00000000,0.99641089,0.08464838,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[44.326,37.821,-4.861],[0.00000000,0.99773677,0.06724091,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[44.400,37.829,-4.815],[0.00000000,0.99875711,0.04984220,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[44.474,37.835,-4.769],[0.00000000,0.99947175,0.03249968,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[44.548,37.839,-4.722],[0.00000000,0.99988356,0.01525976,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[44.622,37.840,-4.676],[0.00000000,0.99999832,-0.00183284,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[44.698,37.838,-4.629],[0.00000000,0.99982447,-0.01873574,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[44.773,37.834,-4.582],[0.00000000,0.99937289,-0.03540943,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[44.849,37.828,-4.534],[0.00000000,0.99865656,-0.05181772,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[44.925,37.819,-4.486],[0.00000000,0.99769022,-0.06792808,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[45.002,37.807,-4.438],[0.00000000,0.99649000,-0.08371184,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[45.079,37.792,-4.389],[0.00000000,0.99507306,-0.09914434,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[45.156,37.776,-4.339],[0.00000000,0.99345721,-0.11420493,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[45.234,37.756,-4.289],[0.00000000,0.99166060,-0.12887689,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[45.313,37.734,-4.238],[0.00000000,0.98970140,-0.14314729,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[45.399,37.707,-4.182],[0.00000000,0.98739148,-0.15829741,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[45.485,37.677,-4.124],[0.00000000,0.98493105,-0.17294744,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[45.573,37.644,-4.066],[0.00000000,0.98234202,-0.18709396,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[45.660,37.608,-4.007],[0.00000000,0.97964509,-0.20073736,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[45.748,37.569,-3.947],[0.00000000,0.97685964,-0.21388138,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[45.837,37.527,-3.885],[0.00000000,0.97400359,-0.22653259,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[46.016,37.434,-3.759],[0.00000000,0.96814393,-0.25039436,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[46.196,37.328,-3.628],[0.00000000,0.96217974,-0.27241539,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[46.379,37.210,-3.492],[0.00000000,0.95620192,-0.29270785,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[46.563,37.080,-3.351],[0.00000000,0.95028093,-0.31139390,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[46.750,36.938,-3.205],[0.00000000,0.94446965,-0.32859867,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[46.938,36.783,-3.052],[0.00000000,0.93880637,-0.34444535,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[47.129,36.616,-2.894],[0.00000000,0.93331758,-0.35905195,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[47.321,36.437,-2.730],[0.00000000,0.92802040,-0.37252938,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[47.516,36.246,-2.559],[0.00000000,0.92292473,-0.38498043,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[47.910,35.827,-2.200],[0.00000000,0.91335138,-0.40717228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[48.313,35.359,-1.814],[0.00000000,0.90458970,-0.42628334,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[48.723,34.843,-1.402],[0.00000000,0.89659614,-0.44284913,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[49.141,34.277,-0.962],[0.00000000,0.88931086,-0.45730317,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[49.566,33.663,-0.495],[0.00000000,0.88266881,-0.46999550,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[50.000,33.000,0.000],[0.00000000,0.87660581,-0.48120916,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[50.000,33.000,5.000],[0.00000000,0.87660581,-0.48120916,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.000,33.000,6.000],[0.00000000,0.87660581,-0.48120916,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.000,33.000,15.000],[0.00000000,0.87660581,-0.48120916,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_14()
    MoveL [[60.000,138.000,6.000],[0.00000000,0.98306230,0.18327171,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.000,138.000,5.000],[0.00000000,0.98306230,0.18327171,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.000,138.000,0.000],[0.00000000,0.98306230,0.18327171,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[66.126,143.146,-5.000],[0.00000000,0.98306230,0.18327171,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.406,176.141,-5.000],[0.00000000,0.98306230,0.18327171,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[105.693,176.382,-5.000],[0.00000000,0.98682908,0.16176642,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[105.980,176.623,-5.000],[0.00000000,0.99012547,0.14018402,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[106.267,176.864,-5.000],[0.00000000,0.99294990,0.11853480,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[106.554,177.106,-5.000],[0.00000000,0.99530102,0.09682907,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[106.841,177.347,-5.000],[0.00000000,0.99717772,0.07507720,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[107.129,177.588,-5.000],[0.00000000,0.99857910,0.05328953,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[107.416,177.829,-5.000],[0.00000000,0.99950449,0.03147647,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[107.703,178.070,-5.000],[0.00000000,0.99995345,0.00964840,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[107.990,178.312,-5.000],[0.00000000,0.99992577,-0.01218427,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[108.277,178.553,-5.000],[0.00000000,0.99942145,-0.03401113,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[108.564,178.794,-5.000],[0.00000000,0.99844075,-0.05582178,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[108.851,179.035,-5.000],[0.00000000,0.99698412,-0.07760582,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[109.139,179.276,-5.000],[0.00000000,0.99505226,-0.09935287,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[109.426,179.518,-5.000],[0.00000000,0.99264610,-0.12105256,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[109.713,179.759,-5.000],[0.00000000,0.98976677,-0.14269455,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[110.000,180.000,-5.000],[0.00000000,0.98641566,-0.16426852,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[110.287,179.759,-5.000],[0.00000000,0.98259436,-0.18576419,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[110.574,179.518,-5.000],[0.00000000,0.97830468,-0.20717131,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[110.861,179.276,-5.000],[0.00000000,0.97354868,-0.22847968,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[111.149,179.035,-5.000],[0.00000000,0.96832863,-0.24967914,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[111.436,178.794,-5.000],[0.00000000,0.96264700,-0.27075959,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[111.723,178.553,-5.000],[0.00000000,0.95650651,-0.29171097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[112.010,178.312,-5.000],[0.00000000,0.94991009,-0.31252331,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[112.297,178.070,-5.000],[0.00000000,0.94286088,-0.33318668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[112.584,177.829,-5.000],[0.00000000,0.93536224,-0.35369123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[112.871,177.588,-5.000],[0.00000000,0.92741774,-0.37402719,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[113.159,177.347,-5.000],[0.00000000,0.91903117,-0.39418486,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[113.446,177.106,-5.000],[0.00000000,0.91020654,-0.41415463,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[113.733,176.864,-5.000],[0.00000000,0.90094804,-0.43392700,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[114.020,176.623,-5.000],[0.00000000,0.89126008,-0.45349252,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[114.307,176.382,-5.000],[0.00000000,0.88114730,-0.47284188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[114.594,176.141,-5.000],[0.00000000,0.87061450,-0.49196585,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[153.874,143.146,-5.000],[0.00000000,0.87061450,-0.49196585,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.000,138.000,0.000],[0.00000000,0.87061450,-0.49196585,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[160.000,138.000,5.000],[0.00000000,0.87061450,-0.49196585,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.000,138.000,6.000],[0.00000000,0.87061450,-0.49196585,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.000,138.000,15.000],[0.00000000,0.87061450,-0.49196585,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_15()
    MoveL [[128.000,110.000,6.000],[0.00000000,0.70710678,0.70710678,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.000,110.000,5.000],[0.00000000,0.70710678,0.70710678,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.000,110.000,0.000],[0.00000000,0.70710678,0.70710678,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[128.000,118.000,-5.000],[0.00000000,0.70710678,0.70710678,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,118.375,-5.000],[0.00000000,0.72424708,0.68954054,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,118.750,-5.000],[0.00000000,0.74095113,0.67155895,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,119.125,-5.000],[0.00000000,0.75720885,0.65317284,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,119.500,-5.000],[0.00000000,0.77301045,0.63439328,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,119.875,-5.000],[0.00000000,0.78834643,0.61523159,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,120.250,-5.000],[0.00000000,0.80320753,0.59569930,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,120.625,-5.000],[0.00000000,0.81758481,0.57580819,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,121.000,-5.000],[0.00000000,0.83146961,0.55557023,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,121.375,-5.000],[0.00000000,0.84485357,0.53499762,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,121.750,-5.000],[0.00000000,0.85772861,0.51410274,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,122.125,-5.000],[0.00000000,0.87008699,0.49289819,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,122.500,-5.000],[0.00000000,0.88192126,0.47139674,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,122.875,-5.000],[0.00000000,0.89322430,0.44961133,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,123.250,-5.000],[0.00000000,0.90398929,0.42755509,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,123.625,-5.000],[0.00000000,0.91420976,0.40524131,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,124.000,-5.000],[0.00000000,0.92387953,0.38268343,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.375,124.000,-5.000],[0.00000000,0.93299280,0.35989504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.750,124.000,-5.000],[0.00000000,0.94154407,0.33688985,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[129.125,124.000,-5.000],[0.00000000,0.94952818,0.31368174,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[129.500,124.000,-5.000],[0.00000000,0.95694034,0.29028468,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[129.875,124.000,-5.000],[0.00000000,0.96377607,0.26671276,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[130.250,124.000,-5.000],[0.00000000,0.97003125,0.24298018,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[130.625,124.000,-5.000],[0.00000000,0.97570213,0.21910124,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[131.000,124.000,-5.000],[0.00000000,0.98078528,0.19509032,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[131.375,124.000,-5.000],[0.00000000,0.98527764,0.17096189,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[131.750,124.000,-5.000],[0.00000000,0.98917651,0.14673047,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[132.125,124.000,-5.000],[0.00000000,0.99247953,0.12241068,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[132.500,124.000,-5.000],[0.00000000,0.99518473,0.09801714,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[132.875,124.000,-5.000],[0.00000000,0.99729046,0.07356456,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[133.250,124.000,-5.000],[0.00000000,0.99879546,0.04906767,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[133.625,124.000,-5.000],[0.00000000,0.99969882,0.02454123,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[134.000,124.000,-5.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[136.000,124.000,-5.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[136.375,124.000,-5.000],[0.00000000,0.99969882,-0.02454123,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[136.750,124.000,-5.000],[0.00000000,0.99879546,-0.04906767,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[137.125,124.000,-5.000],[0.00000000,0.99729046,-0.07356456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[137.500,124.000,-5.000],[0.00000000,0.99518473,-0.09801714,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[137.875,124.000,-5.000],[0.00000000,0.99247953,-0.12241068,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[138.250,124.000,-5.000],[0.00000000,0.98917651,-0.14673047,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[138.625,124.000,-5.000],[0.00000000,0.98527764,-0.17096189,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[139.000,124.000,-5.000],[0.00000000,0.98078528,-0.19509032,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[139.375,124.000,-5.000],[0.00000000,0.97570213,-0.21910124,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[139.750,124.000,-5.000],[0.00000000,0.97003125,-0.24298018,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[140.125,124.000,-5.000],[0.00000000,0.96377607,-0.26671276,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[140.500,124.000,-5.000],[0.00000000,0.95694034,-0.29028468,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[140.875,124.000,-5.000],[0.00000000,0.94952818,-0.31368174,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[141.250,124.000,-5.000],[0.00000000,0.94154407,-0.33688985,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[141.625,124.000,-5.000],[0.00000000,0.93299280,-0.35989504,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,124.000,-5.000],[0.00000000,0.92387953,-0.38268343,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,123.625,-5.000],[0.00000000,0.91420976,-0.40524131,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,123.250,-5.000],[0.00000000,0.90398929,-0.42755509,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,122.875,-5.000],[0.00000000,0.89322430,-0.44961133,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,122.500,-5.000],[0.00000000,0.88192126,-0.47139674,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,122.125,-5.000],[0.00000000,0.87008699,-0.49289819,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,121.750,-5.000],[0.00000000,0.85772861,-0.51410274,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,121.375,-5.000],[0.00000000,0.84485357,-0.53499762,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,121.000,-5.000],[0.00000000,0.83146961,-0.55557023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,120.625,-5.000],[0.00000000,0.81758481,-0.57580819,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,120.250,-5.000],[0.00000000,0.80320753,-0.59569930,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,119.875,-5.000],[0.00000000,0.78834643,-0.61523159,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,119.500,-5.000],[0.00000000,0.77301045,-0.63439328,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,119.125,-5.000],[0.00000000,0.75720885,-0.65317284,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,118.750,-5.000],[0.00000000,0.74095113,-0.67155895,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,118.375,-5.000],[0.00000000,0.72424708,-0.68954054,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,118.000,-5.000],[0.00000000,0.70710678,-0.70710678,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,116.000,-5.000],[0.00000000,0.70710678,-0.70710678,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,115.625,-5.000],[0.00000000,0.68954054,-0.72424708,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,115.250,-5.000],[0.00000000,0.67155895,-0.74095113,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,114.875,-5.000],[0.00000000,0.65317284,-0.75720885,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,114.500,-5.000],[0.00000000,0.63439328,-0.77301045,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,114.125,-5.000],[0.00000000,0.61523159,-0.78834643,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,113.750,-5.000],[0.00000000,0.59569930,-0.80320753,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,113.375,-5.000],[0.00000000,0.57580819,-0.81758481,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,113.000,-5.000],[0.00000000,0.55557023,-0.83146961,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,112.625,-5.000],[0.00000000,0.53499762,-0.84485357,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,112.250,-5.000],[0.00000000,0.51410274,-0.85772861,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,111.875,-5.000],[0.00000000,0.49289819,-0.87008699,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,111.500,-5.000],[0.00000000,0.47139674,-0.88192126,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,111.125,-5.000],[0.00000000,0.44961133,-0.89322430,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,110.750,-5.000],[0.00000000,0.42755509,-0.90398929,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,110.375,-5.000],[0.00000000,0.40524131,-0.91420976,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[142.000,110.000,-5.000],[0.00000000,0.38268343,-0.92387953,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[141.625,110.000,-5.000],[0.00000000,0.35989504,-0.93299280,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[141.250,110.000,-5.000],[0.00000000,0.33688985,-0.94154407,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[140.875,110.000,-5.000],[0.00000000,0.31368174,-0.94952818,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[140.500,110.000,-5.000],[0.00000000,0.29028468,-0.95694034,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[140.125,110.000,-5.000],[0.00000000,0.26671276,-0.96377607,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[139.750,110.000,-5.000],[0.00000000,0.24298018,-0.97003125,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[139.375,110.000,-5.000],[0.00000000,0.21910124,-0.97570213,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[139.000,110.000,-5.000],[0.00000000,0.19509032,-0.98078528,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[138.625,110.000,-5.000],[0.00000000,0.17096189,-0.98527764,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[138.250,110.000,-5.000],[0.00000000,0.14673047,-0.98917651,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[137.875,110.000,-5.000],[0.00000000,0.12241068,-0.99247953,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[137.500,110.000,-5.000],[0.00000000,0.09801714,-0.99518473,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[137.125,110.000,-5.000],[0.00000000,0.07356456,-0.99729046,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[136.750,110.000,-5.000],[0.00000000,0.04906767,-0.99879546,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[136.375,110.000,-5.000],[0.00000000,0.02454123,-0.99969882,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[136.000,110.000,-5.000],[0.00000000,0.00000000,1.00000000,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[128.000,110.000,0.000],[0.00000000,0.00000000,1.00000000,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[128.000,110.000,5.000],[0.00000000,0.00000000,1.00000000,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.000,110.000,6.000],[0.00000000,0.00000000,1.00000000,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.000,110.000,15.000],[0.00000000,0.00000000,1.00000000,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_16()
    MoveL [[184.000,104.000,6.000],[0.00000000,0.98602657,-0.16658811,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.000,104.000,5.000],[0.00000000,0.98602657,-0.16658811,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.000,104.000,0.000],[0.00000000,0.98602657,-0.16658811,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.000,106.785,-1.850],[0.00000000,0.98426418,-0.17670323,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.000,109.391,-3.594],[0.00000000,0.98215851,-0.18805493,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.854,111.472,-5.000],[0.00000000,0.98002189,-0.19888966,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.000,114.062,-5.000],[0.00000000,0.97652144,-0.21542023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.000,116.129,-5.000],[0.00000000,0.97270269,-0.23205489,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.000,118.016,-5.000],[0.00000000,0.96793560,-0.25119848,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[191.000,119.723,-5.000],[0.00000000,0.96190638,-0.27337909,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[191.500,120.509,-5.000],[0.00000000,0.95828759,-0.28580569,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[192.000,121.250,-5.000],[0.00000000,0.95417640,-0.29924470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_43, tBrush \WObj:=wCanvas;
    MoveL [[192.500,121.946,-5.000],[0.00000000,0.94948989,-0.31379762,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[193.000,122.598,-5.000],[0.00000000,0.94412990,-0.32957356,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[193.500,123.204,-5.000],[0.00000000,0.93798059,-0.34668778,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[194.000,123.766,-5.000],[0.00000000,0.93090597,-0.36525892,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[194.500,124.282,-5.000],[0.00000000,0.92274779,-0.38540435,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[195.000,124.754,-5.000],[0.00000000,0.91332424,-0.40723314,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[195.500,125.181,-5.000],[0.00000000,0.90243040,-0.43083567,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[195.750,125.377,-5.000],[0.00000000,0.89636250,-0.44332186,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[196.000,125.563,-5.000],[0.00000000,0.88984158,-0.45626962,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[196.250,125.737,-5.000],[0.00000000,0.88283777,-0.46967805,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[196.500,125.899,-5.000],[0.00000000,0.87532129,-0.48354177,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[196.750,126.051,-5.000],[0.00000000,0.86726307,-0.49785015,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[197.000,126.191,-5.000],[0.00000000,0.85863551,-0.51258663,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[197.250,126.321,-5.000],[0.00000000,0.84941340,-0.52772803,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[197.500,126.438,-5.000],[0.00000000,0.83957489,-0.54324397,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[197.750,126.545,-5.000],[0.00000000,0.82910262,-0.55909645,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[198.000,126.641,-5.000],[0.00000000,0.81798495,-0.57523962,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[198.250,126.725,-5.000],[0.00000000,0.80621708,-0.59161983,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[198.500,126.798,-5.000],[0.00000000,0.79380224,-0.60817596,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[198.750,126.860,-5.000],[0.00000000,0.78075266,-0.62484020,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[199.000,126.910,-5.000],[0.00000000,0.76709031,-0.64153913,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[199.250,126.949,-5.000],[0.00000000,0.75284736,-0.65819515,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[199.500,126.978,-5.000],[0.00000000,0.73806617,-0.67472833,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[199.750,126.994,-5.000],[0.00000000,0.72279895,-0.69105838,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[200.000,127.000,-5.000],[0.00000000,0.70710679,-0.70710677,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[200.250,126.994,-5.000],[0.00000000,0.69105839,-0.72279893,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[200.500,126.978,-5.000],[0.00000000,0.67472835,-0.73806616,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[200.750,126.949,-5.000],[0.00000000,0.65819517,-0.75284734,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[201.000,126.910,-5.000],[0.00000000,0.64153915,-0.76709030,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[201.250,126.860,-5.000],[0.00000000,0.62484022,-0.78075265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[201.500,126.798,-5.000],[0.00000000,0.60817598,-0.79380223,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[201.750,126.725,-5.000],[0.00000000,0.59161985,-0.80621707,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[202.000,126.641,-5.000],[0.00000000,0.57523964,-0.81798493,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[202.250,126.545,-5.000],[0.00000000,0.55909647,-0.82910261,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[202.500,126.438,-5.000],[0.00000000,0.54324399,-0.83957487,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[202.750,126.321,-5.000],[0.00000000,0.52772805,-0.84941339,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[203.000,126.191,-5.000],[0.00000000,0.51258665,-0.85863550,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[203.250,126.051,-5.000],[0.00000000,0.49785017,-0.86726305,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[203.500,125.899,-5.000],[0.00000000,0.48354179,-0.87532127,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[203.750,125.737,-5.000],[0.00000000,0.46967808,-0.88283776,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[204.000,125.563,-5.000],[0.00000000,0.45626964,-0.88984157,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[204.250,125.377,-5.000],[0.00000000,0.44332189,-0.89636249,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[204.500,125.181,-5.000],[0.00000000,0.43083569,-0.90243039,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[205.000,124.754,-5.000],[0.00000000,0.40723316,-0.91332423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[205.500,124.282,-5.000],[0.00000000,0.38540438,-0.92274778,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[206.000,123.766,-5.000],[0.00000000,0.36525894,-0.93090596,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[206.500,123.204,-5.000],[0.00000000,0.34668780,-0.93798058,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.000,122.598,-5.000],[0.00000000,0.32957358,-0.94412989,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[207.500,121.946,-5.000],[0.00000000,0.31379764,-0.94948988,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[208.000,121.250,-5.000],[0.00000000,0.29924473,-0.95417640,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_43, tBrush \WObj:=wCanvas;
    MoveL [[208.500,120.509,-5.000],[0.00000000,0.28580571,-0.95828758,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[209.000,119.723,-5.000],[0.00000000,0.27337911,-0.96190637,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[210.000,118.016,-5.000],[0.00000000,0.25119851,-0.96793559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[211.000,116.129,-5.000],[0.00000000,0.23205491,-0.97270269,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.000,114.063,-5.000],[0.00000000,0.21542026,-0.97652143,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.146,111.472,-5.000],[0.00000000,0.19888969,-0.98002188,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.000,109.391,-3.594],[0.00000000,0.18805496,-0.98215851,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.000,106.785,-1.850],[0.00000000,0.17670326,-0.98426417,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.000,104.000,0.000],[0.00000000,0.16658813,-0.98602657,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[216.000,104.000,5.000],[0.00000000,0.16658813,-0.98602657,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[216.000,104.000,6.000],[0.00000000,0.16658813,-0.98602657,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[216.000,104.000,15.000],[0.00000000,0.16658813,-0.98602657,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_17()
    MoveL [[210.000,114.000,6.000],[0.00000000,0.72962766,-0.68384463,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.000,114.000,5.000],[0.00000000,0.72962766,-0.68384463,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.000,114.000,0.000],[0.00000000,0.72962766,-0.68384463,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[209.091,116.083,-1.420],[0.00000000,0.73408709,-0.67905533,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.182,117.967,-2.728],[0.00000000,0.74057372,-0.67197512,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.279,119.641,-3.917],[0.00000000,0.74949754,-0.66200713,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.377,121.120,-5.000],[0.00000000,0.76148419,-0.64818349,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[206.364,121.140,-5.000],[0.00000000,0.76168520,-0.64794726,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[205.455,122.430,-5.000],[0.00000000,0.77762099,-0.62873333,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[205.000,123.000,-5.000],[0.00000000,0.78726387,-0.61661625,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[204.545,123.521,-5.000],[0.00000000,0.79814731,-0.60246234,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[204.091,123.992,-5.000],[0.00000000,0.81034644,-0.58595106,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[203.636,124.413,-5.000],[0.00000000,0.82390466,-0.56672842,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[203.409,124.605,-5.000],[0.00000000,0.83119318,-0.55598372,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[203.182,124.785,-5.000],[0.00000000,0.83881223,-0.54442084,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[202.955,124.952,-5.000],[0.00000000,0.84674778,-0.53199454,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[202.727,125.107,-5.000],[0.00000000,0.85497884,-0.51866288,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[202.500,125.250,-5.000],[0.00000000,0.86347645,-0.50438915,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[202.273,125.380,-5.000],[0.00000000,0.87220291,-0.48914424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[202.045,125.498,-5.000],[0.00000000,0.88111110,-0.47290933,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[201.818,125.603,-5.000],[0.00000000,0.89014429,-0.45567877,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[201.591,125.696,-5.000],[0.00000000,0.89923639,-0.43746304,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[201.364,125.777,-5.000],[0.00000000,0.90831281,-0.41829156,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[201.136,125.845,-5.000],[0.00000000,0.91729209,-0.39821504,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[200.909,125.901,-5.000],[0.00000000,0.92608822,-0.37730704,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[200.682,125.944,-5.000],[0.00000000,0.93461374,-0.35566438,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[200.455,125.975,-5.000],[0.00000000,0.94278325,-0.33340628,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[200.227,125.994,-5.000],[0.00000000,0.95051724,-0.31067181,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[200.000,126.000,-5.000],[0.00000000,0.95774583,-0.28761594,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[199.773,125.994,-5.000],[0.00000000,0.96441193,-0.26440430,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[199.545,125.975,-5.000],[0.00000000,0.97047368,-0.24120705,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[199.318,125.944,-5.000],[0.00000000,0.97590576,-0.21819245,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[199.091,125.901,-5.000],[0.00000000,0.98069958,-0.19552069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[198.864,125.845,-5.000],[0.00000000,0.98486230,-0.17333854,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[198.636,125.777,-5.000],[0.00000000,0.98841504,-0.15177519,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[198.409,125.696,-5.000],[0.00000000,0.99139036,-0.13093951,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[198.182,125.603,-5.000],[0.00000000,0.99382947,-0.11091880,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[197.955,125.498,-5.000],[0.00000000,0.99577943,-0.09177872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[197.727,125.380,-5.000],[0.00000000,0.99729046,-0.07356447,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[197.500,125.250,-5.000],[0.00000000,0.99841375,-0.05630261,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[197.273,125.107,-5.000],[0.00000000,0.99919954,-0.04000341,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[197.045,124.952,-5.000],[0.00000000,0.99969581,-0.02466340,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[196.818,124.785,-5.000],[0.00000000,0.99994728,-0.01026796,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[196.364,124.413,-5.000],[0.00000000,0.99987534,0.01578914,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[195.909,123.992,-5.000],[0.00000000,0.99926160,0.03842201,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[195.455,123.521,-5.000],[0.00000000,0.99832034,0.05793538,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[195.000,123.000,-5.000],[0.00000000,0.99721007,0.07464638,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[194.545,122.430,-5.000],[0.00000000,0.99604403,0.08886112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[193.636,121.140,-5.000],[0.00000000,0.99383126,0.11090280,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[193.623,121.120,-5.000],[0.00000000,0.99380175,0.11116692,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[192.721,119.641,-3.917],[0.00000000,0.99202340,0.12605387,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.818,117.967,-2.728],[0.00000000,0.99077709,0.13550187,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.909,116.083,-1.420],[0.00000000,0.99006981,0.14057654,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.000,114.000,0.000],[0.00000000,0.98987237,0.14196016,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.000,114.000,5.000],[0.00000000,0.98987237,0.14196016,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.000,114.000,6.000],[0.00000000,0.98987237,0.14196016,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.000,114.000,15.000],[0.00000000,0.98987237,0.14196016,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_18()
    MoveL [[200.000,100.000,6.000],[0.00000000,0.81365658,0.58134582,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.000,100.000,5.000],[0.00000000,0.81365658,0.58134582,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.000,100.000,0.000],[0.00000000,0.81365658,0.58134582,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.000,92.000,-5.000],[0.00000000,0.81365658,0.58134582,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.000,70.000,-5.000],[0.00000000,0.81365658,0.58134582,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.000,62.000,0.000],[0.00000000,0.81365658,0.58134582,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.000,62.000,5.000],[0.00000000,0.81365658,0.58134582,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.000,62.000,6.000],[0.00000000,0.81365658,0.58134582,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.000,62.000,15.000],[0.00000000,0.81365658,0.58134582,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_19()
    MoveL [[120.000,82.000,6.000],[0.00000000,0.70710678,0.70710678,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[120.000,82.000,5.000],[0.00000000,0.70710678,0.70710678,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[120.000,82.000,0.000],[0.00000000,0.70710678,0.70710678,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[120.000,90.000,-5.000],[0.00000000,0.70710678,0.70710678,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.000,109.000,-5.000],[0.00000000,0.70710678,0.70710678,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,109.375,-5.000],[0.00000000,0.72424708,0.68954054,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,109.750,-5.000],[0.00000000,0.74095113,0.67155895,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,110.125,-5.000],[0.00000000,0.75720885,0.65317284,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,110.500,-5.000],[0.00000000,0.77301045,0.63439328,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,110.875,-5.000],[0.00000000,0.78834643,0.61523159,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,111.250,-5.000],[0.00000000,0.80320753,0.59569930,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,111.625,-5.000],[0.00000000,0.81758481,0.57580819,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,112.000,-5.000],[0.00000000,0.83146961,0.55557023,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,112.375,-5.000],[0.00000000,0.84485357,0.53499762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,112.750,-5.000],[0.00000000,0.85772861,0.51410274,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,113.125,-5.000],[0.00000000,0.87008699,0.49289819,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,113.500,-5.000],[0.00000000,0.88192126,0.47139674,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,113.875,-5.000],[0.00000000,0.89322430,0.44961133,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,114.250,-5.000],[0.00000000,0.90398929,0.42755509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,114.625,-5.000],[0.00000000,0.91420976,0.40524131,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[120.000,115.000,-5.000],[0.00000000,0.92387953,0.38268343,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[119.625,115.000,-5.000],[0.00000000,0.93299280,0.35989504,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[119.250,115.000,-5.000],[0.00000000,0.94154407,0.33688985,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[118.875,115.000,-5.000],[0.00000000,0.94952818,0.31368174,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[118.500,115.000,-5.000],[0.00000000,0.95694034,0.29028468,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[118.125,115.000,-5.000],[0.00000000,0.96377607,0.26671276,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[117.750,115.000,-5.000],[0.00000000,0.97003125,0.24298018,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[117.375,115.000,-5.000],[0.00000000,0.97570213,0.21910124,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[117.000,115.000,-5.000],[0.00000000,0.98078528,0.19509032,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[116.625,115.000,-5.000],[0.00000000,0.98527764,0.17096189,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[116.250,115.000,-5.000],[0.00000000,0.98917651,0.14673047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[115.875,115.000,-5.000],[0.00000000,0.99247953,0.12241068,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[115.500,115.000,-5.000],[0.00000000,0.99518473,0.09801714,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[115.125,115.000,-5.000],[0.00000000,0.99729046,0.07356456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[114.750,115.000,-5.000],[0.00000000,0.99879546,0.04906767,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[114.375,115.000,-5.000],[0.00000000,0.99969882,0.02454123,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[114.000,115.000,-5.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[106.000,115.000,-5.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[105.625,115.000,-5.000],[0.00000000,0.99969882,-0.02454123,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[105.250,115.000,-5.000],[0.00000000,0.99879546,-0.04906767,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[104.875,115.000,-5.000],[0.00000000,0.99729046,-0.07356456,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[104.500,115.000,-5.000],[0.00000000,0.99518473,-0.09801714,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[104.125,115.000,-5.000],[0.00000000,0.99247953,-0.12241068,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[103.750,115.000,-5.000],[0.00000000,0.98917651,-0.14673047,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[103.375,115.000,-5.000],[0.00000000,0.98527764,-0.17096189,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[103.000,115.000,-5.000],[0.00000000,0.98078528,-0.19509032,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[102.625,115.000,-5.000],[0.00000000,0.97570213,-0.21910124,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[102.250,115.000,-5.000],[0.00000000,0.97003125,-0.24298018,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[101.875,115.000,-5.000],[0.00000000,0.96377607,-0.26671276,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[101.500,115.000,-5.000],[0.00000000,0.95694034,-0.29028468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[101.125,115.000,-5.000],[0.00000000,0.94952818,-0.31368174,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.750,115.000,-5.000],[0.00000000,0.94154407,-0.33688985,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.375,115.000,-5.000],[0.00000000,0.93299280,-0.35989504,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,115.000,-5.000],[0.00000000,0.92387953,-0.38268343,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,114.625,-5.000],[0.00000000,0.91420976,-0.40524131,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,114.250,-5.000],[0.00000000,0.90398929,-0.42755509,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,113.875,-5.000],[0.00000000,0.89322430,-0.44961133,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,113.500,-5.000],[0.00000000,0.88192126,-0.47139674,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,113.125,-5.000],[0.00000000,0.87008699,-0.49289819,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,112.750,-5.000],[0.00000000,0.85772861,-0.51410274,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,112.375,-5.000],[0.00000000,0.84485357,-0.53499762,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,112.000,-5.000],[0.00000000,0.83146961,-0.55557023,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,111.625,-5.000],[0.00000000,0.81758481,-0.57580819,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,111.250,-5.000],[0.00000000,0.80320753,-0.59569930,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,110.875,-5.000],[0.00000000,0.78834643,-0.61523159,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,110.500,-5.000],[0.00000000,0.77301045,-0.63439328,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,110.125,-5.000],[0.00000000,0.75720885,-0.65317284,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,109.750,-5.000],[0.00000000,0.74095113,-0.67155895,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,109.375,-5.000],[0.00000000,0.72424708,-0.68954054,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,109.000,-5.000],[0.00000000,0.70710678,-0.70710678,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[100.000,90.000,-5.000],[0.00000000,0.70710678,-0.70710678,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.000,82.000,0.000],[0.00000000,0.70710678,-0.70710678,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.000,82.000,5.000],[0.00000000,0.70710678,-0.70710678,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.000,82.000,6.000],[0.00000000,0.70710678,-0.70710678,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.000,82.000,15.000],[0.00000000,0.70710678,-0.70710678,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_20()
    MoveL [[70.000,80.000,6.000],[0.00000000,0.81365658,0.58134582,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.000,80.000,5.000],[0.00000000,0.81365658,0.58134582,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.000,80.000,0.000],[0.00000000,0.81365658,0.58134582,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[70.000,88.000,-5.000],[0.00000000,0.81365658,0.58134582,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.000,134.000,-5.000],[0.00000000,0.81365658,0.58134582,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,134.375,-5.000],[0.00000000,0.82767847,0.56120260,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,134.750,-5.000],[0.00000000,0.84120179,0.54072133,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,135.125,-5.000],[0.00000000,0.85421840,0.51991435,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,135.500,-5.000],[0.00000000,0.86672046,0.49879419,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,135.875,-5.000],[0.00000000,0.87870044,0.47737358,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,136.250,-5.000],[0.00000000,0.89015113,0.45566541,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,136.625,-5.000],[0.00000000,0.90106562,0.43368277,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,137.000,-5.000],[0.00000000,0.91143734,0.41143890,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,137.375,-5.000],[0.00000000,0.92126005,0.38894719,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,137.750,-5.000],[0.00000000,0.93052783,0.36622119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,138.125,-5.000],[0.00000000,0.93923509,0.34327460,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,138.500,-5.000],[0.00000000,0.94737659,0.32012123,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,138.875,-5.000],[0.00000000,0.95494742,0.29677503,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,139.250,-5.000],[0.00000000,0.96194304,0.27325006,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,139.625,-5.000],[0.00000000,0.96835921,0.24956050,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.000,140.000,-5.000],[0.00000000,0.97419208,0.22572061,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.375,140.000,-5.000],[0.00000000,0.97943813,0.20174476,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[70.750,140.000,-5.000],[0.00000000,0.98409421,0.17764738,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[71.125,140.000,-5.000],[0.00000000,0.98815750,0.15344300,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[71.500,140.000,-5.000],[0.00000000,0.99162557,0.12914618,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[71.875,140.000,-5.000],[0.00000000,0.99449631,0.10477158,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[72.250,140.000,-5.000],[0.00000000,0.99676801,0.08033386,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[72.625,140.000,-5.000],[0.00000000,0.99843930,0.05584775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[73.000,140.000,-5.000],[0.00000000,0.99950916,0.03132801,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[73.375,140.000,-5.000],[0.00000000,0.99997695,0.00678939,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[73.750,140.000,-5.000],[0.00000000,0.99984240,-0.01775332,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[74.125,140.000,-5.000],[0.00000000,0.99910558,-0.04228533,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[74.500,140.000,-5.000],[0.00000000,0.99776693,-0.06679188,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[74.875,140.000,-5.000],[0.00000000,0.99582727,-0.09125819,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[75.250,140.000,-5.000],[0.00000000,0.99328775,-0.11566953,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[75.625,140.000,-5.000],[0.00000000,0.99014992,-0.14001119,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[76.000,140.000,-5.000],[0.00000000,0.98641566,-0.16426852,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[144.000,140.000,-5.000],[0.00000000,0.98641566,-0.16426852,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[144.375,140.000,-5.000],[0.00000000,0.98208722,-0.18842689,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[144.750,140.000,-5.000],[0.00000000,0.97716721,-0.21247177,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[145.125,140.000,-5.000],[0.00000000,0.97165858,-0.23638866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[145.500,140.000,-5.000],[0.00000000,0.96556467,-0.26016316,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[145.875,140.000,-5.000],[0.00000000,0.95888914,-0.28378095,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[146.250,140.000,-5.000],[0.00000000,0.95163600,-0.30722780,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[146.625,140.000,-5.000],[0.00000000,0.94380964,-0.33048958,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[147.000,140.000,-5.000],[0.00000000,0.93541476,-0.35355229,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[147.375,140.000,-5.000],[0.00000000,0.92645643,-0.37640204,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[147.750,140.000,-5.000],[0.00000000,0.91694003,-0.39902505,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[148.125,140.000,-5.000],[0.00000000,0.90687130,-0.42140771,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[148.500,140.000,-5.000],[0.00000000,0.89625630,-0.44353652,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[148.875,140.000,-5.000],[0.00000000,0.88510143,-0.46539817,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[149.250,140.000,-5.000],[0.00000000,0.87341341,-0.48697947,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[149.625,140.000,-5.000],[0.00000000,0.86119928,-0.50826744,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,140.000,-5.000],[0.00000000,0.84846640,-0.52924925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,139.625,-5.000],[0.00000000,0.83522243,-0.54991226,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,139.250,-5.000],[0.00000000,0.82147535,-0.57024402,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,138.875,-5.000],[0.00000000,0.80723345,-0.59023229,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,138.500,-5.000],[0.00000000,0.79250530,-0.60986502,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,138.125,-5.000],[0.00000000,0.77729978,-0.62913039,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,137.750,-5.000],[0.00000000,0.76162604,-0.64801680,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,137.375,-5.000],[0.00000000,0.74549352,-0.66651287,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,137.000,-5.000],[0.00000000,0.72891195,-0.68460746,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,136.625,-5.000],[0.00000000,0.71189131,-0.70228966,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,136.250,-5.000],[0.00000000,0.69444185,-0.71954883,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,135.875,-5.000],[0.00000000,0.67657408,-0.73637457,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,135.500,-5.000],[0.00000000,0.65829877,-0.75275675,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,135.125,-5.000],[0.00000000,0.63962693,-0.76868549,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,134.750,-5.000],[0.00000000,0.62056980,-0.78415121,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,134.375,-5.000],[0.00000000,0.60113886,-0.79914459,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,134.000,-5.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,86.000,-5.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,85.625,-5.000],[0.00000000,0.56120260,-0.82767847,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,85.250,-5.000],[0.00000000,0.54072133,-0.84120179,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,84.875,-5.000],[0.00000000,0.51991435,-0.85421840,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,84.500,-5.000],[0.00000000,0.49879419,-0.86672046,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,84.125,-5.000],[0.00000000,0.47737358,-0.87870044,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,83.750,-5.000],[0.00000000,0.45566541,-0.89015113,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,83.375,-5.000],[0.00000000,0.43368277,-0.90106562,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,83.000,-5.000],[0.00000000,0.41143890,-0.91143734,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,82.625,-5.000],[0.00000000,0.38894719,-0.92126005,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,82.250,-5.000],[0.00000000,0.36622119,-0.93052783,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,81.875,-5.000],[0.00000000,0.34327460,-0.93923509,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,81.500,-5.000],[0.00000000,0.32012123,-0.94737659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,81.125,-5.000],[0.00000000,0.29677503,-0.95494742,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,80.750,-5.000],[0.00000000,0.27325006,-0.96194304,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,80.375,-5.000],[0.00000000,0.24956050,-0.96835921,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[150.000,80.000,-5.000],[0.00000000,0.22572061,-0.97419208,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[149.625,80.000,-5.000],[0.00000000,0.20174476,-0.97943813,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[149.250,80.000,-5.000],[0.00000000,0.17764738,-0.98409421,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[148.875,80.000,-5.000],[0.00000000,0.15344300,-0.98815750,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[148.500,80.000,-5.000],[0.00000000,0.12914618,-0.99162557,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[148.125,80.000,-5.000],[0.00000000,0.10477158,-0.99449631,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[147.750,80.000,-5.000],[0.00000000,0.08033386,-0.99676801,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[147.375,80.000,-5.000],[0.00000000,0.05584775,-0.99843930,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[147.000,80.000,-5.000],[0.00000000,0.03132801,-0.99950916,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[146.625,80.000,-5.000],[0.00000000,0.00678939,-0.99997695,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[146.250,80.000,-5.000],[0.00000000,0.01775332,0.99984240,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[145.875,80.000,-5.000],[0.00000000,0.04228533,0.99910558,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[145.500,80.000,-5.000],[0.00000000,0.06679188,0.99776693,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[145.125,80.000,-5.000],[0.00000000,0.09125819,0.99582727,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[144.750,80.000,-5.000],[0.00000000,0.11566953,0.99328775,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[144.375,80.000,-5.000],[0.00000000,0.14001119,0.99014992,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[144.000,80.000,-5.000],[0.00000000,0.16426852,0.98641566,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[78.000,80.000,-5.000],[0.00000000,0.16426852,0.98641566,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.000,80.000,0.000],[0.00000000,0.16426852,0.98641566,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[70.000,80.000,5.000],[0.00000000,0.16426852,0.98641566,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.000,80.000,6.000],[0.00000000,0.16426852,0.98641566,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.000,80.000,15.000],[0.00000000,0.16426852,0.98641566,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_21()
    MoveL [[135.000,158.000,6.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.000,158.000,5.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.000,158.000,0.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.000,166.000,-5.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.000,170.000,-5.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.000,178.000,0.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.000,178.000,5.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.000,178.000,6.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.000,178.000,15.000],[0.00000000,0.58134582,-0.81365658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
ENDMODULE
