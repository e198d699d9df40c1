MODULE Bristle
  ! bristle painting program Bristle: module 1 of 6 (main)
  ! Strokes: examples/portrait_250.csv
  ! Stroke file sha256: 415164db453818e6fc917f6274a0d377d1f6570b28c970d0e521e266a6aebb26
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  ! Counts: 708 strokes, 293 dips, 293 wipes, 49 washes, 49 dries, 22517 moves
  ! Predicted cycle time (planner): 3048.1 s (50.8 min)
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
  CONST zonedata zB0 := [FALSE,0.00,0.00,0.00,0.000,0.00,0.000];
  CONST zonedata zB0_01 := [FALSE,0.01,0.01,0.01,0.002,0.01,0.002];
  CONST zonedata zB0_02 := [FALSE,0.02,0.03,0.03,0.003,0.03,0.003];
  CONST zonedata zB0_03 := [FALSE,0.03,0.04,0.04,0.004,0.04,0.004];
  CONST zonedata zB0_04 := [FALSE,0.04,0.06,0.06,0.006,0.06,0.006];
  CONST zonedata zB0_05 := [FALSE,0.05,0.08,0.08,0.007,0.08,0.007];
  CONST zonedata zB0_06 := [FALSE,0.06,0.09,0.09,0.009,0.09,0.009];
  CONST zonedata zB0_07 := [FALSE,0.07,0.11,0.11,0.011,0.11,0.011];
  CONST zonedata zB0_08 := [FALSE,0.08,0.12,0.12,0.012,0.12,0.012];
  CONST zonedata zB0_09 := [FALSE,0.09,0.14,0.14,0.013,0.14,0.013];
  CONST zonedata zB0_1 := [FALSE,0.10,0.15,0.15,0.015,0.15,0.015];
  CONST zonedata zB0_11 := [FALSE,0.11,0.17,0.17,0.017,0.17,0.017];
  CONST zonedata zB0_12 := [FALSE,0.12,0.18,0.18,0.018,0.18,0.018];
  CONST zonedata zB0_13 := [FALSE,0.13,0.20,0.20,0.019,0.20,0.019];
  CONST zonedata zB0_14 := [FALSE,0.14,0.21,0.21,0.021,0.21,0.021];
  CONST zonedata zB0_15 := [FALSE,0.15,0.22,0.22,0.022,0.22,0.022];
  CONST zonedata zB0_16 := [FALSE,0.16,0.24,0.24,0.024,0.24,0.024];
  CONST zonedata zB0_17 := [FALSE,0.17,0.26,0.26,0.026,0.26,0.026];
  CONST zonedata zB0_18 := [FALSE,0.18,0.27,0.27,0.027,0.27,0.027];
  CONST zonedata zB0_19 := [FALSE,0.19,0.29,0.29,0.028,0.29,0.028];
  CONST zonedata zB0_2 := [FALSE,0.20,0.30,0.30,0.030,0.30,0.030];
  CONST zonedata zB0_21 := [FALSE,0.21,0.32,0.32,0.032,0.32,0.032];
  CONST zonedata zB0_22 := [FALSE,0.22,0.33,0.33,0.033,0.33,0.033];
  CONST zonedata zB0_23 := [FALSE,0.23,0.35,0.35,0.035,0.35,0.035];
  CONST zonedata zB0_24 := [FALSE,0.24,0.36,0.36,0.036,0.36,0.036];
  CONST zonedata zB0_25 := [FALSE,0.25,0.38,0.38,0.037,0.38,0.037];
  CONST zonedata zB0_26 := [FALSE,0.26,0.39,0.39,0.039,0.39,0.039];
  CONST zonedata zB0_27 := [FALSE,0.27,0.41,0.41,0.041,0.41,0.041];
  CONST zonedata zB0_28 := [FALSE,0.28,0.42,0.42,0.042,0.42,0.042];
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
  CONST zonedata zB0_42 := [FALSE,0.42,0.63,0.63,0.063,0.63,0.063];
  CONST zonedata zB0_43 := [FALSE,0.43,0.65,0.65,0.065,0.65,0.065];
  CONST zonedata zB0_44 := [FALSE,0.44,0.66,0.66,0.066,0.66,0.066];
  CONST zonedata zB0_45 := [FALSE,0.45,0.68,0.68,0.068,0.68,0.068];
  CONST zonedata zB0_46 := [FALSE,0.46,0.69,0.69,0.069,0.69,0.069];
  CONST zonedata zB0_47 := [FALSE,0.47,0.70,0.70,0.070,0.70,0.070];
  CONST zonedata zB0_48 := [FALSE,0.48,0.72,0.72,0.072,0.72,0.072];
  CONST zonedata zB0_49 := [FALSE,0.49,0.73,0.73,0.073,0.73,0.073];
  CONST zonedata zB0_5 := [FALSE,0.50,0.75,0.75,0.075,0.75,0.075];
  CONST zonedata zB0_51 := [FALSE,0.51,0.77,0.77,0.076,0.77,0.076];
  CONST zonedata zB0_52 := [FALSE,0.52,0.78,0.78,0.078,0.78,0.078];
  CONST zonedata zB0_53 := [FALSE,0.53,0.80,0.80,0.080,0.80,0.080];
  CONST zonedata zB0_54 := [FALSE,0.54,0.81,0.81,0.081,0.81,0.081];
  CONST zonedata zB0_55 := [FALSE,0.55,0.83,0.83,0.083,0.83,0.083];
  CONST zonedata zB0_56 := [FALSE,0.56,0.84,0.84,0.084,0.84,0.084];
  CONST zonedata zB0_57 := [FALSE,0.57,0.85,0.85,0.085,0.85,0.085];
  CONST zonedata zB0_58 := [FALSE,0.58,0.87,0.87,0.087,0.87,0.087];
  CONST zonedata zB0_59 := [FALSE,0.59,0.89,0.89,0.088,0.89,0.088];
  CONST zonedata zB0_6 := [FALSE,0.60,0.90,0.90,0.090,0.90,0.090];
  CONST zonedata zB0_61 := [FALSE,0.61,0.92,0.92,0.091,0.92,0.091];
  CONST zonedata zB0_62 := [FALSE,0.62,0.93,0.93,0.093,0.93,0.093];
  CONST zonedata zB0_63 := [FALSE,0.63,0.95,0.95,0.095,0.95,0.095];
  CONST zonedata zB0_64 := [FALSE,0.64,0.96,0.96,0.096,0.96,0.096];
  CONST zonedata zB0_65 := [FALSE,0.65,0.98,0.98,0.098,0.98,0.098];
  CONST zonedata zB0_66 := [FALSE,0.66,0.99,0.99,0.099,0.99,0.099];
  CONST zonedata zB0_67 := [FALSE,0.67,1.01,1.01,0.101,1.01,0.101];
  CONST zonedata zB0_68 := [FALSE,0.68,1.02,1.02,0.102,1.02,0.102];
  CONST zonedata zB0_69 := [FALSE,0.69,1.03,1.03,0.103,1.03,0.103];
  CONST zonedata zB0_7 := [FALSE,0.70,1.05,1.05,0.105,1.05,0.105];
  CONST zonedata zB0_71 := [FALSE,0.71,1.06,1.06,0.106,1.06,0.106];
  CONST zonedata zB0_72 := [FALSE,0.72,1.08,1.08,0.108,1.08,0.108];
  CONST zonedata zB0_73 := [FALSE,0.73,1.09,1.09,0.110,1.09,0.110];
  CONST zonedata zB0_74 := [FALSE,0.74,1.11,1.11,0.111,1.11,0.111];
  CONST zonedata zB0_75 := [FALSE,0.75,1.12,1.12,0.112,1.12,0.112];
  CONST zonedata zB0_76 := [FALSE,0.76,1.14,1.14,0.114,1.14,0.114];
  CONST zonedata zB0_77 := [FALSE,0.77,1.16,1.16,0.115,1.16,0.115];
  CONST zonedata zB0_78 := [FALSE,0.78,1.17,1.17,0.117,1.17,0.117];
  CONST zonedata zB0_79 := [FALSE,0.79,1.19,1.19,0.118,1.19,0.118];
  CONST zonedata zB0_8 := [FALSE,0.80,1.20,1.20,0.120,1.20,0.120];
  CONST zonedata zB0_81 := [FALSE,0.81,1.22,1.22,0.121,1.22,0.121];
  CONST zonedata zB0_82 := [FALSE,0.82,1.23,1.23,0.123,1.23,0.123];
  CONST zonedata zB0_83 := [FALSE,0.83,1.24,1.24,0.124,1.24,0.124];
  CONST zonedata zB0_84 := [FALSE,0.84,1.26,1.26,0.126,1.26,0.126];
  CONST zonedata zB0_85 := [FALSE,0.85,1.27,1.27,0.128,1.27,0.128];
  CONST zonedata zB0_86 := [FALSE,0.86,1.29,1.29,0.129,1.29,0.129];
  CONST zonedata zB0_87 := [FALSE,0.87,1.30,1.30,0.131,1.30,0.131];
  CONST zonedata zB0_88 := [FALSE,0.88,1.32,1.32,0.132,1.32,0.132];
  CONST zonedata zB0_89 := [FALSE,0.89,1.33,1.33,0.134,1.33,0.134];
  CONST zonedata zB0_9 := [FALSE,0.90,1.35,1.35,0.135,1.35,0.135];
  CONST zonedata zB0_91 := [FALSE,0.91,1.36,1.36,0.137,1.36,0.137];
  CONST zonedata zB0_92 := [FALSE,0.92,1.38,1.38,0.138,1.38,0.138];
  CONST zonedata zB0_93 := [FALSE,0.93,1.40,1.40,0.140,1.40,0.140];
  CONST zonedata zB0_94 := [FALSE,0.94,1.41,1.41,0.141,1.41,0.141];
  CONST zonedata zB0_95 := [FALSE,0.95,1.42,1.42,0.142,1.42,0.142];
  CONST zonedata zB0_96 := [FALSE,0.96,1.44,1.44,0.144,1.44,0.144];
  CONST zonedata zB0_97 := [FALSE,0.97,1.46,1.46,0.145,1.46,0.145];
  CONST zonedata zB0_98 := [FALSE,0.98,1.47,1.47,0.147,1.47,0.147];
  CONST zonedata zB0_99 := [FALSE,0.99,1.48,1.48,0.148,1.48,0.148];
  ! the configuration the program starts from, and resumes from
  CONST jointtarget jHome := [[0.0000,28.0913,21.8724,0.0000,40.0363,0.0000],[9E9,9E9,9E9,9E9,9E9,9E9]];
  CONST string sPartDir := "HOME:/Bristle/";
  ! Resume: nLastStroke counts the strokes painted to the end. Start main again to continue after it (from jHome, re-dipping first); set it to 0 to start over.
  PERS num nLastStroke := 0;
  VAR bool bResume := FALSE;
  PROC main()
    ! configuration monitoring: the controller keeps the planned configurations
    ConfL \On;
    ConfJ \On;
    bResume := nLastStroke > 0;
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
    IF nLastStroke < 133 THEN
      Load \Dynamic, sPartDir \File:="Bristle_P001.mod";
      %"Part001"%;
      UnLoad sPartDir \File:="Bristle_P001.mod";
    ENDIF
    IF nLastStroke < 284 THEN
      Load \Dynamic, sPartDir \File:="Bristle_P002.mod";
      %"Part002"%;
      UnLoad sPartDir \File:="Bristle_P002.mod";
    ENDIF
    IF nLastStroke < 430 THEN
      Load \Dynamic, sPartDir \File:="Bristle_P003.mod";
      %"Part003"%;
      UnLoad sPartDir \File:="Bristle_P003.mod";
    ENDIF
    IF nLastStroke < 582 THEN
      Load \Dynamic, sPartDir \File:="Bristle_P004.mod";
      %"Part004"%;
      UnLoad sPartDir \File:="Bristle_P004.mod";
    ENDIF
    IF nLastStroke < 708 THEN
      Load \Dynamic, sPartDir \File:="Bristle_P005.mod";
      %"Part005"%;
      UnLoad sPartDir \File:="Bristle_P005.mod";
    ENDIF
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
  ERROR
    IF ERRNO = ERR_LOADED TRYNEXT;
    RAISE;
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
  PROC Dip_grey50()
    MoveL [[136.700,397.100,25.000],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[136.700,397.100,24.000],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[136.700,397.100,13.000],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, fine, tBrush \WObj:=wobj0;
    WaitTime \InPos, 0.300;
    MoveL [[136.700,397.100,24.000],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[136.700,397.100,25.000],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[136.700,397.100,64.000],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Wipe_grey50()
    MoveL [[150.143,374.698,49.486],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[150.593,373.949,49.000],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, fine, tBrush \WObj:=wobj0;
    MoveL [[150.593,373.949,41.000],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[143.389,385.953,41.000],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[141.063,389.830,49.000],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[140.809,390.252,49.871],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[136.700,397.100,64.000],[0.00000000,0.26696927,-0.96370504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Redip_grey50()
    ! resume: dip in grey50 from jHome, as the program's first dip there
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
    MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vResumeJ, fine, tBrush;
    Dip_grey50;
    Wipe_grey50;
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
  ENDPROC
  PROC Dip_grey70()
    MoveL [[62.100,415.400,25.000],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[62.100,415.400,24.000],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[62.100,415.400,13.000],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, fine, tBrush \WObj:=wobj0;
    WaitTime \InPos, 0.300;
    MoveL [[62.100,415.400,24.000],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[62.100,415.400,25.000],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[62.100,415.400,64.000],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Wipe_grey70()
    MoveL [[77.819,394.532,49.486],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[78.345,393.834,49.000],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, fine, tBrush \WObj:=wobj0;
    MoveL [[78.345,393.834,41.000],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[69.922,405.016,41.000],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, fine, tBrush \WObj:=wobj0;
    MoveL [[67.201,408.628,49.000],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v3, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[66.905,409.021,49.871],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe_v2, zB0_5, tBrush \WObj:=wobj0;
    MoveL [[62.100,415.400,64.000],[0.00000000,0.94835443,0.31721265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Redip_grey70()
    ! resume: dip in grey70 from jHome, as the program's first dip there
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
    MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vResumeJ, fine, tBrush;
    Dip_grey70;
    Wipe_grey70;
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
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
ENDMODULE
