MODULE Bristle
  ! bristle painting program Bristle: one module
  ! Strokes: synthetic.json
  ! Stroke file sha256: 0000000000000000000000000000000000000000000000000000000000000000
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  ! Counts: 3 strokes, 2 dips, 1 wipes, 2 washes, 2 dries, 82 moves
  ! Predicted cycle time (planner): 32.0 s (0.5 min)
  ! Controller: IRC5 (RobotWare 6); robot base in the world (set in the controller): [[0.000,0.000,0.000],[1.00000000,0.00000000,0.00000000,0.00000000]]
  ! the brush (flat12: TCP at the bristle tip, z out of the brush) and the canvas (origin at a corner, z out of the surface)
  PERS tooldata tBrush := [TRUE,[[0.000,0.000,110.000],[1.00000000,0.00000000,0.00000000,0.00000000]],[0.120,[0.000,0.000,45.000],[1,0,0,0],0,0,0]];
  PERS wobjdata wCanvas := [FALSE,TRUE,"",[[500.000,-125.000,120.000],[0.70710678,0.00000000,0.00000000,0.70710678]],[[0,0,0],[1,0,0,0]]];
  CONST speeddata vTravelJoint := [700.0,500.0,5000,1000];
  CONST speeddata vResumeJ := [500.0,500.0,5000,1000];
  CONST speeddata vResumeL := [50.0,500.0,5000,1000];
  CONST speeddata vDip := [50.0,500.0,5000,1000];
  CONST speeddata vWipe := [50.0,500.0,5000,1000];
  CONST speeddata vApproach := [50.0,500.0,5000,1000];
  CONST speeddata vPaint := [100.0,500.0,5000,1000];
  CONST speeddata vWash := [50.0,500.0,5000,1000];
  CONST speeddata vDry := [50.0,500.0,5000,1000];
  ! the configuration the program starts from, and resumes from
  CONST jointtarget jHome := [[0.0000,24.4574,20.4825,0.0000,45.0601,-180.0000],[9E9,9E9,9E9,9E9,9E9,9E9]];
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
      ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,130.0064],[9E9,9E9,9E9,9E9,9E9,9E9]];
    ELSE
      MoveAbsJ [[4.2588,42.8863,-7.8961,0.0000,55.0098,117.1772],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveJ [[270.000,-321.700,190.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush \WObj:=wobj0;
      MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,130.0064],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
    ENDIF
    Wash_v2;
    MoveAbsJ [[-49.9936,32.7431,8.2147,0.0000,49.0422,130.0064],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
    MoveJ [[157.300,-389.400,190.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush \WObj:=wobj0;
    MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,111.9965],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
    Dry_v2;
    MoveAbsJ [[-68.0035,32.7397,8.2199,0.0000,49.0404,111.9965],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
    MoveJ [[375.000,0.000,190.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush \WObj:=wobj0;
    MoveAbsJ [[0.0000,24.4574,20.4825,0.0000,45.0601,180.0000],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
  PROC Dip_grey10()
    MoveL [[270.000,321.700,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, fine, tBrush \WObj:=wobj0;
    MoveL [[270.000,321.700,64.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Wipe_grey10()
    MoveL [[297.000,321.700,43.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, fine, tBrush \WObj:=wobj0;
    MoveL [[280.800,321.700,43.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, z1, tBrush \WObj:=wobj0;
    MoveL [[280.800,321.700,64.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWipe, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Wash()
    MoveL [[270.000,-321.700,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[265.625,-314.122,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[256.875,-314.122,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[252.500,-321.700,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[256.875,-329.278,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[265.625,-329.278,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[270.000,-321.700,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[270.000,-321.700,84.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Dry()
    MoveL [[157.300,-389.400,27.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,50.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,27.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,50.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Dip_grey30()
    MoveL [[206.800,365.500,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, fine, tBrush \WObj:=wobj0;
    MoveL [[206.800,365.500,64.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDip, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Redip_grey30()
    ! resume: dip in grey30 from jHome, as the program's first dip there
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
    MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,-119.5012],[9E9,9E9,9E9,9E9,9E9,9E9]], vResumeJ, fine, tBrush;
    Dip_grey30;
    MoveAbsJ jHome, vResumeJ, fine, tBrush;
  ENDPROC
  PROC Wash_v2()
    MoveL [[270.000,-321.700,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[265.625,-314.122,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[256.875,-314.122,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[252.500,-321.700,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[256.875,-329.278,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[265.625,-329.278,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[270.000,-321.700,14.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
    MoveL [[270.000,-321.700,84.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vWash, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Dry_v2()
    MoveL [[157.300,-389.400,27.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,50.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,27.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
    MoveL [[157.300,-389.400,50.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vDry, fine, tBrush \WObj:=wobj0;
  ENDPROC
  PROC Part001()
    ! stroke 1: source stroke 0, grey10
    IF nLastStroke < 1 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,-130.0064],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[0.0000,24.4574,20.4825,0.0000,45.0601,-180.0000],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveJ [[270.000,321.700,190.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush \WObj:=wobj0;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,-130.0064],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      MoveAbsJ [[49.9936,32.7431,8.2147,0.0000,49.0422,-130.0064],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveJ [[297.000,321.700,190.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush \WObj:=wobj0;
      MoveAbsJ [[47.2862,51.5657,4.5888,0.0000,33.8456,-132.7138],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Wipe_grey10;
      MoveAbsJ [[48.8835,34.0714,6.1679,0.0000,49.7607,-131.1165],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveJ [[400.000,-45.000,190.000],[0.00000000,0.59349802,0.80483545,0.00000000],[-1,0,-4,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush \WObj:=wobj0;
      MoveAbsJ [[-6.4188,35.9973,15.1897,0.0000,38.8131,-293.6075],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_1;
      nLastStroke := 1;
    ENDIF
    ! stroke 2: source stroke 1, grey30
    IF nLastStroke < 2 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-229.9936],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[2.2605,25.4204,19.1039,0.0000,45.4757,-284.9282],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveJ [[270.000,-321.700,190.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush \WObj:=wobj0;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-229.9936],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-49.9936,32.7431,8.2147,0.0000,49.0422,-229.9936],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveJ [[157.300,-389.400,190.000],[0.00000000,1.00000000,0.00000000,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush \WObj:=wobj0;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-248.0035],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,32.7397,8.2199,0.0000,49.0404,-248.0035],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveJ [[206.800,365.500,190.000],[0.00000000,1.00000000,0.00000000,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush \WObj:=wobj0;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,-119.5012],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      MoveAbsJ [[60.4988,32.7354,8.2265,0.0000,49.0381,-119.5012],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveJ [[340.000,25.000,190.000],[0.00000000,0.16385956,-0.98648368,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush \WObj:=wobj0;
      MoveAbsJ [[4.2054,25.9796,31.1650,0.0000,32.8554,-14.6566],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_2;
      nLastStroke := 2;
    ENDIF
    ! stroke 3: source stroke 2, grey30
    IF nLastStroke < 3 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[120.000,60.000,15.000],[0.00000000,0.98006658,-0.19866933,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-4.4672,14.6017,33.7801,0.0000,41.6183,-23.3291],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveJ [[440.000,-5.000,190.000],[0.00000000,0.83349215,0.55253129,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush \WObj:=wobj0;
        MoveAbsJ [[-0.6511,42.4549,4.3402,0.0000,43.2049,112.2673],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_3;
      nLastStroke := 3;
    ENDIF
  ENDPROC
  PROC Stroke_1()
    MoveL [[80.000,100.000,0.000],[0.00000000,0.98877108,0.14943813,0.00000000],[-1,0,-4,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[87.589,102.530,-4.000],[0.00000000,0.98877108,0.14943813,0.00000000],[-1,0,-4,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.000,110.000,-4.000],[0.00000000,0.98877108,0.14943813,0.00000000],[-1,0,-4,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.411,117.470,-4.000],[0.00000000,0.98877108,0.14943813,0.00000000],[0,0,-4,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.000,120.000,0.000],[0.00000000,0.98877108,0.14943813,0.00000000],[0,0,-4,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[140.000,120.000,15.000],[0.00000000,0.98877108,0.14943813,0.00000000],[0,0,-4,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_2()
    MoveL [[150.000,160.000,0.000],[0.00000000,0.58168309,0.81341550,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.572,162.971,-4.000],[0.00000000,0.58168309,0.81341550,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.000,170.000,-4.000],[0.00000000,0.58168309,0.81341550,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.428,177.029,-4.000],[0.00000000,0.58168309,0.81341550,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.000,180.000,0.000],[0.00000000,0.58168309,0.81341550,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.000,180.000,15.000],[0.00000000,0.58168309,0.81341550,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_3()
    MoveL [[120.000,60.000,0.000],[0.00000000,0.98006658,-0.19866933,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[126.400,55.200,-5.000],[0.00000000,0.98006658,-0.19866933,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.000,45.000,-5.000],[0.00000000,0.98006658,-0.19866933,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.600,34.800,-5.000],[0.00000000,0.98006658,-0.19866933,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.000,30.000,0.000],[0.00000000,0.98006658,-0.19866933,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[160.000,30.000,15.000],[0.00000000,0.98006658,-0.19866933,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
ENDMODULE
