MODULE Bristle_P003
  ! bristle painting program Bristle: module 4 of 8: part 3, strokes 185..294; loaded and run by Bristle:main
  ! Strokes: examples/portrait_250.csv
  ! Stroke file sha256: 415164db453818e6fc917f6274a0d377d1f6570b28c970d0e521e266a6aebb26
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  PROC Part003()
    ! stroke 185: source stroke 34, grey50
    IF nLastStroke < 185 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-11.2756,37.6180,12.5014,0.0000,39.8806,219.6238],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_185;
      nLastStroke := 185;
    ENDIF
    ! stroke 186: source stroke 34, grey50
    IF nLastStroke < 186 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-10.2588,36.2713,14.7368,0.0000,38.9918,220.6407],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_186;
      nLastStroke := 186;
    ENDIF
    ! stroke 187: source stroke 38, grey50
    IF nLastStroke < 187 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-5.0306,11.1665,52.0015,0.0000,26.8320,224.5547],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_187;
      nLastStroke := 187;
    ENDIF
    ! stroke 188: source stroke 38, grey50
    IF nLastStroke < 188 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[112.395,249.900,15.000],[0.00000000,0.35371913,-0.93535169,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.8853,11.0527,52.1451,0.0000,26.8022,225.6848],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_188;
      nLastStroke := 188;
    ENDIF
    ! stroke 189: source stroke 38, grey50
    IF nLastStroke < 189 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-0.7329,11.0007,52.2107,0.0000,26.7887,229.6193],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_189;
      nLastStroke := 189;
    ENDIF
    ! stroke 190: source stroke 38, grey50
    IF nLastStroke < 190 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[131.202,249.900,15.000],[0.00000000,0.33917550,-0.94072312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.4206,11.0106,52.1982,0.0000,26.7912,231.7673],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_190;
      nLastStroke := 190;
    ENDIF
    ! stroke 191: source stroke 28, grey10
    IF nLastStroke < 191 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[17.2995,38.9572,10.2619,0.0000,40.7809,161.0070],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_191;
      nLastStroke := 191;
    ENDIF
    ! stroke 192: source stroke 28, grey10
    IF nLastStroke < 192 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[249.900,108.326,15.000],[0.00000000,0.89215242,-0.45173450,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[17.6868,37.4393,12.7990,0.0000,39.7616,161.3969],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_192;
      nLastStroke := 192;
    ENDIF
    ! stroke 193: source stroke 28, grey10
    IF nLastStroke < 193 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[18.0914,35.9452,15.2756,0.0000,38.7792,160.2282],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_193;
      nLastStroke := 193;
    ENDIF
    ! stroke 194: source stroke 28, grey10
    IF nLastStroke < 194 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[249.900,127.018,15.000],[0.00000000,0.89302689,-0.45000330,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[18.5141,34.4720,17.6960,0.0000,37.8320,162.0019],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_194;
      nLastStroke := 194;
    ENDIF
    ! stroke 195: source stroke 31, grey10
    IF nLastStroke < 195 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[9.4174,33.5005,19.2797,0.0000,37.2198,204.1691],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_195;
      nLastStroke := 195;
    ENDIF
    ! stroke 196: source stroke 31, grey10
    IF nLastStroke < 196 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[7.8271,33.6286,19.0715,0.0000,37.2999,202.5789],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_196;
      nLastStroke := 196;
    ENDIF
    ! stroke 197: source stroke 31, grey10
    IF nLastStroke < 197 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[6.7176,34.5256,17.6083,0.0000,37.8661,201.4693],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_197;
      nLastStroke := 197;
    ENDIF
    ! stroke 198: source stroke 31, grey10
    IF nLastStroke < 198 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[6.1067,36.1745,14.8969,0.0000,38.9286,200.8584],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_198;
      nLastStroke := 198;
    ENDIF
    ! stroke 199: source stroke 226, grey10
    IF nLastStroke < 199 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[246.868,0.100,15.000],[0.00000000,0.65966751,-0.75155756,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.7006,57.5440,-22.1416,0.0000,54.5976,201.1515],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_199;
      nLastStroke := 199;
    ENDIF
    ! stroke 200: source stroke 226, grey10
    IF nLastStroke < 200 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[249.900,8.402,15.000],[0.00000000,0.60572973,-0.79567047,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.2555,55.8257,-19.0643,0.0000,53.2387,209.6927],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_200;
      nLastStroke := 200;
    ENDIF
    ! stroke 201: source stroke 50, grey30
    IF nLastStroke < 201 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-8.6936,55.4817,-18.4499,0.0000,52.9682,154.9408],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_201;
      nLastStroke := 201;
    ENDIF
    ! stroke 202: source stroke 50, grey30
    IF nLastStroke < 202 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[60.025,0.100,15.000],[0.00000000,0.79644067,-0.60471668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.4056,55.1183,-17.8014,0.0000,52.6831,157.0114],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_202;
      nLastStroke := 202;
    ENDIF
    ! stroke 203: source stroke 50, grey30
    IF nLastStroke < 203 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[71.336,0.419,15.000],[0.00000000,0.80253234,-0.59660861,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.1311,54.7482,-17.1416,0.0000,52.3934,157.1236],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_203;
      nLastStroke := 203;
    ENDIF
    ! stroke 204: source stroke 43, grey30
    IF nLastStroke < 204 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-25.1691,18.3532,42.3901,0.0000,29.2567,157.6347],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_204;
      nLastStroke := 204;
    ENDIF
    ! stroke 205: source stroke 43, grey30
    IF nLastStroke < 205 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[0.100,245.750,15.000],[0.00000000,0.71052788,-0.70366905,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-26.1625,16.6382,44.7766,0.0000,28.5852,153.2817],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_205;
      nLastStroke := 205;
    ENDIF
    ! stroke 206: source stroke 43, grey30
    IF nLastStroke < 206 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[5.774,249.900,15.000],[0.00000000,0.72098760,-0.69294797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-25.4878,15.6051,46.1871,0.0000,28.2078,152.2400],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_206;
      nLastStroke := 206;
    ENDIF
    ! stroke 207: source stroke 32, grey30
    IF nLastStroke < 207 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[2.0283,31.9691,21.7555,0.0000,36.2754,188.5436],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_207;
      nLastStroke := 207;
    ENDIF
    ! stroke 208: source stroke 32, grey30
    IF nLastStroke < 208 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[2.3370,30.2491,24.5039,0.0000,35.2470,188.8524],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_208;
      nLastStroke := 208;
    ENDIF
    ! stroke 209: source stroke 32, grey30
    IF nLastStroke < 209 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[3.3115,29.1238,26.2826,0.0000,34.5936,189.8268],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_209;
      nLastStroke := 209;
    ENDIF
    ! stroke 210: source stroke 32, grey30
    IF nLastStroke < 210 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[4.9602,28.6197,27.0743,0.0000,34.3060,191.4756],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_210;
      nLastStroke := 210;
    ENDIF
    ! stroke 211: source stroke 82, grey10
    IF nLastStroke < 211 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[13.7101,41.6709,5.6762,0.0000,42.6529,222.8050],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_211;
      nLastStroke := 211;
    ENDIF
    ! stroke 212: source stroke 82, grey10
    IF nLastStroke < 212 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[235.049,80.209,15.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.6896,41.3817,6.1677,0.0000,42.4506,223.7845],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_212;
      nLastStroke := 212;
    ENDIF
    ! stroke 213: source stroke 82, grey10
    IF nLastStroke < 213 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[242.475,78.541,15.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.5750,42.0094,5.1000,0.0000,42.8906,224.6698],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_213;
      nLastStroke := 213;
    ENDIF
    ! stroke 214: source stroke 239, grey10
    IF nLastStroke < 214 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[237.861,21.295,15.000],[0.00000000,0.30901743,-0.95105637,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.2660,52.4391,-13.0400,0.0000,50.6009,247.2659],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_214;
      nLastStroke := 214;
    ENDIF
    ! stroke 215: source stroke 239, grey10
    IF nLastStroke < 215 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[243.147,18.696,15.000],[0.00000000,0.30901743,-0.95105637,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.7919,53.2432,-14.4652,0.0000,51.2220,247.7918],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_215;
      nLastStroke := 215;
    ENDIF
    ! stroke 216: source stroke 69, grey10
    IF nLastStroke < 216 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[12.4448,56.9220,-21.0262,0.0000,54.1042,229.6701],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_216;
      nLastStroke := 216;
    ENDIF
    ! stroke 217: source stroke 69, grey10
    IF nLastStroke < 217 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[228.150,0.100,15.000],[0.00000000,0.44443784,-0.89580969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.6589,56.5702,-20.3961,0.0000,53.8259,228.8841],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_217;
      nLastStroke := 217;
    ENDIF
    ! stroke 218: source stroke 69, grey10
    IF nLastStroke < 218 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[220.981,0.100,15.000],[0.00000000,0.41119718,-0.91154642,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.8685,56.2441,-19.8125,0.0000,53.5684,232.3084],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_218;
      nLastStroke := 218;
    ENDIF
    ! stroke 219: source stroke 110, grey10
    IF nLastStroke < 219 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[227.790,45.257,15.000],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.7371,47.2910,-3.9992,0.0000,46.7083,208.5051],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_219;
      nLastStroke := 219;
    ENDIF
    ! stroke 220: source stroke 110, grey10
    IF nLastStroke < 220 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[232.033,46.427,15.000],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.2776,47.2555,-3.9375,0.0000,46.6820,209.0457],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_220;
      nLastStroke := 220;
    ENDIF
    ! stroke 221: source stroke 110, grey10
    IF nLastStroke < 221 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[13.7065,47.7698,-4.8334,0.0000,47.0637,209.4745],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_221;
      nLastStroke := 221;
    ENDIF
    ! stroke 222: source stroke 70, grey10
    IF nLastStroke < 222 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[246.144,0.100,15.000],[0.00000000,0.44676977,-0.89464897,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.6222,57.5030,-22.0680,0.0000,54.5650,230.5490],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_222;
      nLastStroke := 222;
    ENDIF
    ! stroke 223: source stroke 70, grey10
    IF nLastStroke < 223 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[238.975,0.100,15.000],[0.00000000,0.44676984,-0.89464893,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.8436,57.1114,-21.3657,0.0000,54.2543,229.7704],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_223;
      nLastStroke := 223;
    ENDIF
    ! stroke 224: source stroke 70, grey10
    IF nLastStroke < 224 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[12.0602,56.7464,-20.7115,0.0000,53.9652,233.6078],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_224;
      nLastStroke := 224;
    ENDIF
    ! stroke 225: source stroke 62, grey10
    IF nLastStroke < 225 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[249.900,61.310,15.000],[0.00000000,0.62865525,-0.77768411,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.8922,45.3858,-0.6946,0.0000,45.3088,207.9903],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_225;
      nLastStroke := 225;
    ENDIF
    ! stroke 226: source stroke 62, grey10
    IF nLastStroke < 226 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[249.900,45.925,15.000],[0.00000000,0.65178916,-0.75840022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.3797,48.2040,-5.5912,0.0000,47.3872,204.0264],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_226;
      nLastStroke := 226;
    ENDIF
    ! stroke 227: source stroke 62, grey10
    IF nLastStroke < 227 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[14.7895,50.2239,-9.1312,0.0000,48.9073,202.7058],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_227;
      nLastStroke := 227;
    ENDIF
    ! stroke 228: source stroke 40, grey10
    IF nLastStroke < 228 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[198.221,113.768,15.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.7345,34.4344,17.7574,0.0000,37.8082,129.9352],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_228;
      nLastStroke := 228;
    ENDIF
    ! stroke 229: source stroke 40, grey10
    IF nLastStroke < 229 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[196.538,106.345,15.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.2998,35.5936,15.8552,0.0000,38.5512,129.5005],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_229;
      nLastStroke := 229;
    ENDIF
    ! stroke 230: source stroke 40, grey10
    IF nLastStroke < 230 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[199.938,99.534,15.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.5989,36.8173,13.8327,0.0000,39.3500,129.7996],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_230;
      nLastStroke := 230;
    ENDIF
    ! stroke 231: source stroke 35, grey10
    IF nLastStroke < 231 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[17.3604,38.7121,10.6729,0.0000,40.6150,162.8547],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_231;
      nLastStroke := 231;
    ENDIF
    ! stroke 232: source stroke 35, grey10
    IF nLastStroke < 232 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[249.900,109.809,15.000],[0.00000000,0.88500778,-0.46557624,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[17.7499,37.2008,13.1958,0.0000,39.6034,163.2449],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_232;
      nLastStroke := 232;
    ENDIF
    ! stroke 233: source stroke 35, grey10
    IF nLastStroke < 233 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[18.1565,35.7125,15.6593,0.0000,38.6282,160.7863],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_233;
      nLastStroke := 233;
    ENDIF
    ! stroke 234: source stroke 35, grey10
    IF nLastStroke < 234 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[249.900,128.471,15.000],[0.00000000,0.88625716,-0.46319354,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[18.5815,34.2446,18.0676,0.0000,37.6878,163.7683],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_234;
      nLastStroke := 234;
    ENDIF
    ! stroke 235: source stroke 51, grey10
    IF nLastStroke < 235 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-23.4305,21.6720,37.6219,0.0000,30.7061,166.9996],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_235;
      nLastStroke := 235;
    ENDIF
    ! stroke 236: source stroke 51, grey10
    IF nLastStroke < 236 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,226.825,15.000],[0.00000000,0.65669802,-0.75415364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-24.5706,19.4465,40.8406,0.0000,29.7129,163.3323],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_236;
      nLastStroke := 236;
    ENDIF
    ! stroke 237: source stroke 51, grey10
    IF nLastStroke < 237 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[1.881,237.986,15.000],[0.00000000,0.66684974,-0.74519221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-25.1685,17.6665,43.3523,0.0000,28.9812,161.1827],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_237;
      nLastStroke := 237;
    ENDIF
    ! stroke 238: source stroke 57, grey50
    IF nLastStroke < 238 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-17.0764,28.6133,27.0843,0.0000,34.3024,181.8902],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_238;
      nLastStroke := 238;
    ENDIF
    ! stroke 239: source stroke 57, grey50
    IF nLastStroke < 239 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[12.470,158.767,15.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-18.2513,28.9330,26.5826,0.0000,34.4844,180.7153],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_239;
      nLastStroke := 239;
    ENDIF
    ! stroke 240: source stroke 57, grey50
    IF nLastStroke < 240 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-18.9354,29.9427,24.9898,0.0000,35.0675,180.0312],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_240;
      nLastStroke := 240;
    ENDIF
    ! stroke 241: source stroke 61, grey50
    IF nLastStroke < 241 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[24.260,104.299,15.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.2832,36.9698,13.5796,0.0000,39.4506,210.4941],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_241;
      nLastStroke := 241;
    ENDIF
    ! stroke 242: source stroke 61, grey50
    IF nLastStroke < 242 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[17.562,107.913,15.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.3238,36.6700,14.0768,0.0000,39.2531,209.4535],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_242;
      nLastStroke := 242;
    ENDIF
    ! stroke 243: source stroke 61, grey50
    IF nLastStroke < 243 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-16.2777,37.2468,13.1193,0.0000,39.6339,208.4996],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_243;
      nLastStroke := 243;
    ENDIF
    ! stroke 244: source stroke 84, grey50
    IF nLastStroke < 244 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[5.223,53.628,15.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.0205,46.5189,-2.6571,0.0000,46.1382,149.6191],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_244;
      nLastStroke := 244;
    ENDIF
    ! stroke 245: source stroke 84, grey50
    IF nLastStroke < 245 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.928,49.597,15.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.4013,47.4761,-4.3217,0.0000,46.8456,149.2384],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_245;
      nLastStroke := 245;
    ENDIF
    ! stroke 246: source stroke 55, grey50
    IF nLastStroke < 246 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-11.2227,53.5453,-15.0015,0.0000,51.4563,106.3361],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_246;
      nLastStroke := 246;
    ENDIF
    ! stroke 247: source stroke 55, grey50
    IF nLastStroke < 247 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[24.682,19.223,15.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.7862,52.2916,-12.7789,0.0000,50.4873,105.7726],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_247;
      nLastStroke := 247;
    ENDIF
    ! stroke 248: source stroke 55, grey50
    IF nLastStroke < 248 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-11.7965,50.7119,-9.9899,0.0000,49.2780,105.7622],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_248;
      nLastStroke := 248;
    ENDIF
    ! stroke 249: source stroke 44, grey50
    IF nLastStroke < 249 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[121.408,26.468,15.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.4346,48.7140,-6.4827,0.0000,47.7687,188.6785],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_249;
      nLastStroke := 249;
    ENDIF
    ! stroke 250: source stroke 44, grey50
    IF nLastStroke < 250 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[0.4798,48.5243,-6.1510,0.0000,47.6267,189.5929],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_250;
      nLastStroke := 250;
    ENDIF
    ! stroke 251: source stroke 44, grey50
    IF nLastStroke < 251 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[134.186,32.969,15.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.1268,47.4650,-4.3023,0.0000,46.8373,190.2399],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_251;
      nLastStroke := 251;
    ENDIF
    ! stroke 252: source stroke 47, grey50
    IF nLastStroke < 252 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-5.6648,42.6974,3.9261,0.0000,43.3765,279.1805],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_252;
      nLastStroke := 252;
    ENDIF
    ! stroke 253: source stroke 47, grey50
    IF nLastStroke < 253 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[76.450,66.526,15.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.3906,41.7717,5.5047,0.0000,42.7236,278.4546],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_253;
      nLastStroke := 253;
    ENDIF
    ! stroke 254: source stroke 47, grey50
    IF nLastStroke < 254 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-6.5318,40.4483,7.7497,0.0000,41.8020,278.3135],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_254;
      nLastStroke := 254;
    ENDIF
    ! stroke 255: source stroke 59, grey50
    IF nLastStroke < 255 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[128.559,77.247,15.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.4824,39.4293,9.4685,0.0000,41.1022,250.9967],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_255;
      nLastStroke := 255;
    ENDIF
    ! stroke 256: source stroke 59, grey50
    IF nLastStroke < 256 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-0.5174,39.0954,10.0297,0.0000,40.8748,249.9969],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_256;
      nLastStroke := 256;
    ENDIF
    ! stroke 257: source stroke 59, grey50
    IF nLastStroke < 257 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[116.735,85.354,15.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.1419,38.0533,11.7752,0.0000,40.1714,249.3724],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_257;
      nLastStroke := 257;
    ENDIF
    ! stroke 258: source stroke 46, grey50
    IF nLastStroke < 258 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[185.159,174.225,15.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.4626,24.4344,33.5137,0.0000,32.0518,239.8422],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_258;
      nLastStroke := 258;
    ENDIF
    ! stroke 259: source stroke 46, grey50
    IF nLastStroke < 259 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[11.4039,25.2807,32.2317,0.0000,32.4876,240.7835],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_259;
      nLastStroke := 259;
    ENDIF
    ! stroke 260: source stroke 46, grey50
    IF nLastStroke < 260 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[199.111,170.927,15.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.6919,25.4019,32.0472,0.0000,32.5509,242.0715],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_260;
      nLastStroke := 260;
    ENDIF
    ! stroke 261: source stroke 45, grey50
    IF nLastStroke < 261 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[210.998,207.654,15.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.3920,20.1551,39.8250,0.0000,30.0199,196.0740],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_261;
      nLastStroke := 261;
    ENDIF
    ! stroke 262: source stroke 45, grey50
    IF nLastStroke < 262 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[14.9614,20.1782,39.7917,0.0000,30.0301,194.6435],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_262;
      nLastStroke := 262;
    ENDIF
    ! stroke 263: source stroke 45, grey50
    IF nLastStroke < 263 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[199.458,199.147,15.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.9007,20.9972,38.6067,0.0000,30.3961,193.5828],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_263;
      nLastStroke := 263;
    ENDIF
    ! stroke 264: source stroke 68, grey70
    IF nLastStroke < 264 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[19.4081,31.6113,22.3301,0.0000,36.0586,157.7028],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_264;
      nLastStroke := 264;
    ENDIF
    ! stroke 265: source stroke 68, grey70
    IF nLastStroke < 265 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[249.900,138.157,15.000],[0.00000000,0.91258416,-0.40888892,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[19.0435,32.7394,20.5135,0.0000,36.7472,157.3136],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_265;
      nLastStroke := 265;
    ENDIF
    ! stroke 266: source stroke 68, grey70
    IF nLastStroke < 266 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[18.4133,33.6887,18.9737,0.0000,37.3376,156.5566],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_266;
      nLastStroke := 266;
    ENDIF
    ! stroke 267: source stroke 54, grey70
    IF nLastStroke < 267 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[184.119,170.390,15.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.1685,25.0098,32.6432,0.0000,32.3470,181.1476],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_267;
      nLastStroke := 267;
    ENDIF
    ! stroke 268: source stroke 54, grey70
    IF nLastStroke < 268 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[11.4322,24.7010,33.1110,0.0000,32.1880,182.4112],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_268;
      nLastStroke := 268;
    ENDIF
    ! stroke 269: source stroke 54, grey70
    IF nLastStroke < 269 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[194.239,180.545,15.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.2292,23.7265,34.5779,0.0000,31.6956,183.2083],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_269;
      nLastStroke := 269;
    ENDIF
    ! stroke 270: source stroke 53, grey70
    IF nLastStroke < 270 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[80.018,249.900,15.000],[0.00000000,0.23033025,-0.97311252,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.1960,11.6977,51.3275,0.0000,26.9748,233.1709],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_270;
      nLastStroke := 270;
    ENDIF
    ! stroke 271: source stroke 53, grey70
    IF nLastStroke < 271 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-8.4546,11.4774,51.6077,0.0000,26.9148,231.5944],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_271;
      nLastStroke := 271;
    ENDIF
    ! stroke 272: source stroke 53, grey70
    IF nLastStroke < 272 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[95.558,249.900,15.000],[0.00000000,0.26831630,-0.96333087,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.7141,11.2993,51.8336,0.0000,26.8671,232.1577],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_272;
      nLastStroke := 272;
    ENDIF
    ! stroke 273: source stroke 87, grey70
    IF nLastStroke < 273 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[136.345,161.892,15.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.9217,25.5595,31.8070,0.0000,32.6335,251.3655],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_273;
      nLastStroke := 273;
    ENDIF
    ! stroke 274: source stroke 87, grey70
    IF nLastStroke < 274 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[0.6730,25.2433,32.2886,0.0000,32.4681,250.1168],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_274;
      nLastStroke := 274;
    ENDIF
    ! stroke 275: source stroke 87, grey70
    IF nLastStroke < 275 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[124.371,169.777,15.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.1091,24.2644,33.7699,0.0000,31.9656,249.3347],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_275;
      nLastStroke := 275;
    ENDIF
    ! stroke 276: source stroke 65, grey70
    IF nLastStroke < 276 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[196.234,249.900,15.000],[0.00000000,0.39826386,-0.91727090,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.8980,12.7231,50.0093,0.0000,27.2676,238.9587],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_276;
      nLastStroke := 276;
    ENDIF
    ! stroke 277: source stroke 65, grey70
    IF nLastStroke < 277 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[189.025,249.900,15.000],[0.00000000,0.39885485,-0.91701407,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.3592,12.3993,50.4280,0.0000,27.1727,237.3460],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_277;
      nLastStroke := 277;
    ENDIF
    ! stroke 278: source stroke 65, grey70
    IF nLastStroke < 278 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[12.8084,12.1085,50.8020,0.0000,27.0894,231.2043],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_278;
      nLastStroke := 278;
    ENDIF
    ! stroke 279: source stroke 48, grey70
    IF nLastStroke < 279 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[175.384,195.647,15.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[9.3998,20.7651,38.9438,0.0000,30.2912,212.7994],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_279;
      nLastStroke := 279;
    ENDIF
    ! stroke 280: source stroke 48, grey70
    IF nLastStroke < 280 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[181.816,199.717,15.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.7141,20.2976,39.6197,0.0000,30.0827,214.1138],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_280;
      nLastStroke := 280;
    ENDIF
    ! stroke 281: source stroke 48, grey70
    IF nLastStroke < 281 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[12.0632,20.6861,39.0582,0.0000,30.2557,215.4629],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_281;
      nLastStroke := 281;
    ENDIF
    ! stroke 282: source stroke 49, grey70
    IF nLastStroke < 282 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[226.435,121.791,15.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.0133,34.1809,18.1715,0.0000,37.6476,223.4514],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_282;
      nLastStroke := 282;
    ENDIF
    ! stroke 283: source stroke 49, grey70
    IF nLastStroke < 283 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[15.9967,34.7618,17.2216,0.0000,38.0166,224.4348],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_283;
      nLastStroke := 283;
    ENDIF
    ! stroke 284: source stroke 49, grey70
    IF nLastStroke < 284 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[240.644,123.697,15.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[17.0831,34.5270,17.6060,0.0000,37.8670,225.5212],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_284;
      nLastStroke := 284;
    ENDIF
    ! stroke 285: source stroke 78, grey70
    IF nLastStroke < 285 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[249.900,165.847,15.000],[0.00000000,0.24068579,-0.97060309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[20.4948,28.5184,27.2329,0.0000,34.2486,262.6407],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_285;
      nLastStroke := 285;
    ENDIF
    ! stroke 286: source stroke 78, grey70
    IF nLastStroke < 286 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[21.3608,26.2984,30.6762,0.0000,33.0254,260.8009],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_286;
      nLastStroke := 286;
    ENDIF
    ! stroke 287: source stroke 78, grey70
    IF nLastStroke < 287 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[246.944,191.548,15.000],[0.00000000,0.26126897,-0.96526604,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[21.5709,24.4985,33.4171,0.0000,32.0844,261.2802],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_287;
      nLastStroke := 287;
    ENDIF
    ! stroke 288: source stroke 58, grey70
    IF nLastStroke < 288 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[221.581,141.426,15.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.0747,30.8779,23.5031,0.0000,35.6189,225.4904],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_288;
      nLastStroke := 288;
    ENDIF
    ! stroke 289: source stroke 58, grey70
    IF nLastStroke < 289 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[16.0910,31.4873,22.5288,0.0000,35.9839,226.5067],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_289;
      nLastStroke := 289;
    ENDIF
    ! stroke 290: source stroke 58, grey70
    IF nLastStroke < 290 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[235.848,142.841,15.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[17.2422,31.3015,22.8263,0.0000,35.8722,227.6579],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_290;
      nLastStroke := 290;
    ENDIF
    ! stroke 291: source stroke 71, grey30
    IF nLastStroke < 291 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[17.8595,13.1886,49.4035,0.0000,27.4079,217.3573],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_291;
      nLastStroke := 291;
    ENDIF
    ! stroke 292: source stroke 71, grey30
    IF nLastStroke < 292 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[198.120,249.900,15.000],[0.00000000,0.57626158,-0.81726531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.2971,12.8130,49.8927,0.0000,27.2943,215.9210],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_292;
      nLastStroke := 292;
    ENDIF
    ! stroke 293: source stroke 71, grey30
    IF nLastStroke < 293 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[14.7093,12.4698,50.3370,0.0000,27.1932,214.3966],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_293;
      nLastStroke := 293;
    ENDIF
    ! stroke 294: source stroke 73, grey30
    IF nLastStroke < 294 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[118.200,119.393,15.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.0235,32.3924,21.0738,0.0000,36.5338,224.2592],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_294;
      nLastStroke := 294;
    ENDIF
  ENDPROC
  PROC Stroke_185()
    MoveL [[44.410,95.793,6.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.410,95.793,5.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.410,95.793,0.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.457,103.736,-5.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.581,111.037,-5.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.179,114.381,-5.000],[0.00000000,0.33317329,-0.94286561,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.799,117.727,-5.000],[0.00000000,0.33171157,-0.94338085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.418,121.072,-5.000],[0.00000000,0.32921298,-0.94425569,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.073,124.422,-5.000],[0.00000000,0.32671209,-0.94512391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[41.035,124.790,-5.000],[0.00000000,0.32671209,-0.94512391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[40.652,128.508,-5.000],[0.00000000,0.32465200,-0.94583354,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.301,132.229,-5.000],[0.00000000,0.32259036,-0.94653867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[40.267,132.596,-5.000],[0.00000000,0.32259036,-0.94653867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[39.881,136.684,-5.000],[0.00000000,0.32086296,-0.94712563,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.526,140.775,-5.000],[0.00000000,0.31913450,-0.94770943,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[39.494,141.142,-5.000],[0.00000000,0.31913450,-0.94770943,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[39.107,145.600,-5.000],[0.00000000,0.31766540,-0.94820287,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.747,150.060,-5.000],[0.00000000,0.31619555,-0.94869404,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[38.718,150.427,-5.000],[0.00000000,0.31619555,-0.94869404,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[38.329,155.254,-5.000],[0.00000000,0.31493097,-0.94911458,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.965,160.083,-5.000],[0.00000000,0.31366583,-0.94953344,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[37.937,160.449,-5.000],[0.00000000,0.31366583,-0.94953344,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[37.546,165.645,-5.000],[0.00000000,0.31256591,-0.94989607,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.179,170.842,-5.000],[0.00000000,0.31146557,-0.95025744,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[37.154,171.209,-5.000],[0.00000000,0.31146557,-0.95025744,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[36.761,176.773,-5.000],[0.00000000,0.31050016,-0.95057333,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.390,182.338,-5.000],[0.00000000,0.30953443,-0.95088823,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[36.366,182.704,-5.000],[0.00000000,0.30953443,-0.95088823,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[35.971,188.636,-5.000],[0.00000000,0.30868032,-0.95116584,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.598,194.569,-5.000],[0.00000000,0.30782595,-0.95144269,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[35.555,195.247,-5.000],[0.00000000,0.30782595,-0.95144269,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[35.179,201.235,-5.000],[0.00000000,0.30743478,-0.95156916,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.812,207.224,-5.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.523,211.936,-5.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.034,219.921,0.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[34.034,219.921,5.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.034,219.921,6.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.034,219.921,15.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_186()
    MoveL [[53.021,102.299,6.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.021,102.299,5.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.021,102.299,0.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[52.068,110.242,-5.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[51.832,112.203,-5.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[51.438,115.492,-5.000],[0.00000000,0.33317204,-0.94286605,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.063,118.783,-5.000],[0.00000000,0.33170909,-0.94338173,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.689,122.075,-5.000],[0.00000000,0.32921107,-0.94425636,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.349,125.370,-5.000],[0.00000000,0.32671075,-0.94512438,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[50.310,125.748,-5.000],[0.00000000,0.32671075,-0.94512438,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[49.932,129.421,-5.000],[0.00000000,0.32465095,-0.94583390,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.586,133.098,-5.000],[0.00000000,0.32258960,-0.94653893,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[49.550,133.472,-5.000],[0.00000000,0.32258960,-0.94653893,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[49.168,137.524,-5.000],[0.00000000,0.32086235,-0.94712584,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.816,141.578,-5.000],[0.00000000,0.31913404,-0.94770959,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[48.784,141.950,-5.000],[0.00000000,0.31913404,-0.94770959,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[48.399,146.377,-5.000],[0.00000000,0.31766503,-0.94820300,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.042,150.806,-5.000],[0.00000000,0.31619526,-0.94869413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[48.012,151.177,-5.000],[0.00000000,0.31619526,-0.94869413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[47.625,155.978,-5.000],[0.00000000,0.31493073,-0.94911466,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.264,160.780,-5.000],[0.00000000,0.31366565,-0.94953350,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[47.236,161.150,-5.000],[0.00000000,0.31366565,-0.94953350,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[46.847,166.323,-5.000],[0.00000000,0.31256576,-0.94989613,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.481,171.497,-5.000],[0.00000000,0.31146545,-0.95025748,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[46.455,171.866,-5.000],[0.00000000,0.31146545,-0.95025748,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[46.064,177.410,-5.000],[0.00000000,0.31050006,-0.95057336,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.695,182.955,-5.000],[0.00000000,0.30953435,-0.95088826,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[45.670,183.324,-5.000],[0.00000000,0.30953435,-0.95088826,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[45.277,189.238,-5.000],[0.00000000,0.30868025,-0.95116587,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.905,195.153,-5.000],[0.00000000,0.30782589,-0.95144270,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[44.863,195.817,-5.000],[0.00000000,0.30782589,-0.95144270,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[44.486,201.805,-5.000],[0.00000000,0.30743475,-0.95156916,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.163,207.083,-5.000],[0.00000000,0.30708998,-0.95168048,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[44.119,207.794,-4.555],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[43.673,215.068,0.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.673,215.068,5.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.673,215.068,6.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.673,215.068,15.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_187()
    MoveL [[102.984,249.900,6.000],[0.00000000,0.34541872,-0.93844867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[102.984,249.900,5.000],[0.00000000,0.34541872,-0.93844867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[102.984,249.900,0.000],[0.00000000,0.34541872,-0.93844867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[103.112,249.009,-0.562],[0.00000000,0.34541872,-0.93844867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[103.240,248.119,-1.125],[0.00000000,0.34204594,-0.93968323,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[103.355,247.226,-1.687],[0.00000000,0.33866875,-0.94090567,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[104.031,241.969,-5.000],[0.00000000,0.33866875,-0.94090567,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[104.198,240.673,-5.000],[0.00000000,0.33866875,-0.94090567,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[104.964,234.723,-5.000],[0.00000000,0.33559209,-0.94200740,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.653,228.762,-5.000],[0.00000000,0.33251185,-0.94309908,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.883,226.769,-5.000],[0.00000000,0.33251185,-0.94309908,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.571,220.809,-5.000],[0.00000000,0.32963339,-0.94410901,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.186,214.840,-5.000],[0.00000000,0.32675186,-0.94511016,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.444,212.346,-5.000],[0.00000000,0.32675186,-0.94511016,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.059,206.378,-5.000],[0.00000000,0.32405395,-0.94603860,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.606,200.403,-5.000],[0.00000000,0.32135340,-0.94695934,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.881,197.406,-5.000],[0.00000000,0.32135340,-0.94695934,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.428,191.431,-5.000],[0.00000000,0.31882031,-0.94781518,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.911,185.450,-5.000],[0.00000000,0.31628493,-0.94866424,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.194,181.950,-5.000],[0.00000000,0.31628493,-0.94866424,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.678,175.969,-5.000],[0.00000000,0.31507566,-0.94906656,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.077,170.696,-5.000],[0.00000000,0.31400948,-0.94941985,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[111.130,169.986,-4.555],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[111.681,162.719,0.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[111.681,162.719,5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.681,162.719,6.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.681,162.719,15.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_188()
    MoveL [[112.395,249.900,6.000],[0.00000000,0.35371913,-0.93535169,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.395,249.900,5.000],[0.00000000,0.35371913,-0.93535169,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.395,249.900,0.000],[0.00000000,0.35371913,-0.93535169,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[112.437,249.636,-0.167],[0.00000000,0.35371913,-0.93535169,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[112.480,249.373,-0.334],[0.00000000,0.34620534,-0.93815876,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[112.514,249.108,-0.501],[0.00000000,0.33866928,-0.94090548,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[113.433,241.968,-5.000],[0.00000000,0.33866928,-0.94090548,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[113.454,241.803,-5.000],[0.00000000,0.33866928,-0.94090548,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[114.221,235.852,-5.000],[0.00000000,0.33559257,-0.94200723,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.909,229.891,-5.000],[0.00000000,0.33251228,-0.94309893,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.152,227.781,-5.000],[0.00000000,0.33251228,-0.94309893,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.841,221.821,-5.000],[0.00000000,0.32963378,-0.94410888,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.456,215.852,-5.000],[0.00000000,0.32675222,-0.94511004,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.725,213.249,-5.000],[0.00000000,0.32675222,-0.94511004,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.340,207.280,-5.000],[0.00000000,0.32405427,-0.94603849,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.887,201.305,-5.000],[0.00000000,0.32135369,-0.94695924,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.171,198.206,-5.000],[0.00000000,0.32135369,-0.94695924,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.718,192.231,-5.000],[0.00000000,0.31882057,-0.94781509,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.202,186.251,-5.000],[0.00000000,0.31628518,-0.94866416,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.493,182.654,-5.000],[0.00000000,0.31628518,-0.94866416,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.976,176.673,-5.000],[0.00000000,0.31507578,-0.94906652,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.429,170.690,-5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.785,165.983,-5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.389,158.006,0.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.389,158.006,5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.389,158.006,6.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.389,158.006,15.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_189()
    MoveL [[121.801,249.900,6.000],[0.00000000,0.33913084,-0.94073922,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.801,249.900,5.000],[0.00000000,0.33913084,-0.94073922,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.801,249.900,0.000],[0.00000000,0.33913084,-0.94073922,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[122.705,242.931,-4.392],[0.00000000,0.33913084,-0.94073922,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[122.830,241.966,-5.000],[0.00000000,0.33859517,-0.94093215,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[123.477,236.981,-5.000],[0.00000000,0.33582385,-0.94192481,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.165,231.020,-5.000],[0.00000000,0.33251271,-0.94309878,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.422,228.793,-5.000],[0.00000000,0.33251271,-0.94309878,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.110,222.833,-5.000],[0.00000000,0.32963417,-0.94410874,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.726,216.864,-5.000],[0.00000000,0.32675256,-0.94510992,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.006,214.151,-5.000],[0.00000000,0.32675256,-0.94510992,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.621,208.183,-5.000],[0.00000000,0.32405459,-0.94603838,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.168,202.208,-5.000],[0.00000000,0.32135398,-0.94695914,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.462,199.006,-5.000],[0.00000000,0.32135398,-0.94695914,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.009,193.031,-5.000],[0.00000000,0.31882084,-0.94781500,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.492,187.051,-5.000],[0.00000000,0.31628541,-0.94866408,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.791,183.357,-5.000],[0.00000000,0.31628541,-0.94866408,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.274,177.377,-5.000],[0.00000000,0.31507590,-0.94906648,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.727,171.394,-5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.083,166.687,-5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.687,158.709,0.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.687,158.709,5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.687,158.709,6.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.687,158.709,15.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_190()
    MoveL [[131.202,249.900,6.000],[0.00000000,0.33917550,-0.94072312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.202,249.900,5.000],[0.00000000,0.33917550,-0.94072312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.202,249.900,0.000],[0.00000000,0.33917550,-0.94072312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.968,244.005,-3.715],[0.00000000,0.33917550,-0.94072312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.232,241.967,-5.000],[0.00000000,0.33802492,-0.94113716,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.733,238.110,-5.000],[0.00000000,0.33584641,-0.94191676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.415,232.204,-5.000],[0.00000000,0.33251313,-0.94309863,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.692,229.805,-5.000],[0.00000000,0.33251313,-0.94309863,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.380,223.845,-5.000],[0.00000000,0.32963455,-0.94410861,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.996,217.877,-5.000],[0.00000000,0.32675291,-0.94510980,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.287,215.054,-5.000],[0.00000000,0.32675291,-0.94510980,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.902,209.086,-5.000],[0.00000000,0.32405491,-0.94603828,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.449,203.111,-5.000],[0.00000000,0.32135426,-0.94695905,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.752,199.806,-5.000],[0.00000000,0.32135426,-0.94695905,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.299,193.831,-5.000],[0.00000000,0.31882110,-0.94781491,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.783,187.851,-5.000],[0.00000000,0.31628565,-0.94866400,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.089,184.061,-5.000],[0.00000000,0.31628565,-0.94866400,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.572,178.081,-5.000],[0.00000000,0.31507601,-0.94906644,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.971,172.808,-5.000],[0.00000000,0.31400952,-0.94941983,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[139.025,172.098,-4.555],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[139.575,164.831,0.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[139.575,164.831,5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.575,164.831,6.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.575,164.831,15.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_191()
    MoveL [[249.900,98.979,6.000],[0.00000000,0.89216207,-0.45171544,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,98.979,5.000],[0.00000000,0.89216207,-0.45171544,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,98.979,0.000],[0.00000000,0.89216207,-0.45171544,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[244.830,98.621,-3.176],[0.00000000,0.89216207,-0.45171544,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.920,98.416,-5.000],[0.00000000,0.89260718,-0.45083525,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.761,98.263,-5.000],[0.00000000,0.89293682,-0.45018200,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.694,97.871,-5.000],[0.00000000,0.89370894,-0.44864723,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[234.180,97.831,-5.000],[0.00000000,0.89370894,-0.44864723,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[229.242,97.448,-5.000],[0.00000000,0.89466111,-0.44674545,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.307,97.024,-5.000],[0.00000000,0.89560923,-0.44484166,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[223.985,96.996,-5.000],[0.00000000,0.89560923,-0.44484166,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[219.372,96.599,-5.000],[0.00000000,0.89667936,-0.44268060,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.764,96.158,-5.000],[0.00000000,0.89774428,-0.44051698,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[214.440,96.127,-5.000],[0.00000000,0.89774428,-0.44051698,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[210.155,95.717,-5.000],[0.00000000,0.89895531,-0.43804036,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.874,95.259,-5.000],[0.00000000,0.90015950,-0.43556041,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[205.550,95.224,-5.000],[0.00000000,0.90015950,-0.43556041,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[201.594,94.801,-5.000],[0.00000000,0.90154056,-0.43269460,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.644,94.328,-5.000],[0.00000000,0.90291249,-0.42982442,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[197.317,94.289,-5.000],[0.00000000,0.90291249,-0.42982442,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[193.694,93.855,-5.000],[0.00000000,0.90450108,-0.42647133,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.077,93.367,-5.000],[0.00000000,0.90607721,-0.42311238,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.461,92.879,-5.000],[0.00000000,0.90696348,-0.42120927,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.849,92.361,-5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[181.227,92.129,-5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[173.308,90.993,0.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.308,90.993,5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.308,90.993,6.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.308,90.993,15.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_192()
    MoveL [[249.900,108.326,6.000],[0.00000000,0.89215242,-0.45173450,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,108.326,5.000],[0.00000000,0.89215242,-0.45173450,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,108.326,0.000],[0.00000000,0.89215242,-0.45173450,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[244.376,107.937,-3.461],[0.00000000,0.89215242,-0.45173450,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.920,107.763,-5.000],[0.00000000,0.89251412,-0.45101946,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.077,107.563,-5.000],[0.00000000,0.89293211,-0.45019135,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.780,107.153,-5.000],[0.00000000,0.89370912,-0.44864686,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[233.464,107.128,-5.000],[0.00000000,0.89370912,-0.44864686,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[228.483,106.742,-5.000],[0.00000000,0.89466134,-0.44674499,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.506,106.314,-5.000],[0.00000000,0.89560950,-0.44484111,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[223.190,106.287,-5.000],[0.00000000,0.89560950,-0.44484111,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[218.530,105.886,-5.000],[0.00000000,0.89667970,-0.44267993,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.873,105.440,-5.000],[0.00000000,0.89774468,-0.44051617,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[213.557,105.410,-5.000],[0.00000000,0.89774468,-0.44051617,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[209.217,104.994,-5.000],[0.00000000,0.89895580,-0.43803934,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.881,104.531,-5.000],[0.00000000,0.90016009,-0.43555919,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[204.565,104.497,-5.000],[0.00000000,0.90016009,-0.43555919,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[200.546,104.067,-5.000],[0.00000000,0.90154132,-0.43269303,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.532,103.586,-5.000],[0.00000000,0.90291341,-0.42982249,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[196.216,103.548,-5.000],[0.00000000,0.90291341,-0.42982249,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[192.519,103.105,-5.000],[0.00000000,0.90450227,-0.42646880,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.828,102.608,-5.000],[0.00000000,0.90607868,-0.42310923,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.137,102.110,-5.000],[0.00000000,0.90696421,-0.42120770,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.451,101.581,-5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.525,100.588,-5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.606,99.452,0.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[166.606,99.452,5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.606,99.452,6.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.606,99.452,15.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_193()
    MoveL [[249.900,117.673,6.000],[0.00000000,0.89827005,-0.43944387,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.673,5.000],[0.00000000,0.89827005,-0.43944387,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.673,0.000],[0.00000000,0.89827005,-0.43944387,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.796,117.662,-0.066],[0.00000000,0.89827005,-0.43944387,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[249.691,117.652,-0.131],[0.00000000,0.89516082,-0.44574333,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[249.586,117.645,-0.197],[0.00000000,0.89200740,-0.45202078,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[243.729,117.236,-3.866],[0.00000000,0.89200740,-0.45202078,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.920,117.109,-5.000],[0.00000000,0.89229680,-0.45144924,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.392,116.863,-5.000],[0.00000000,0.89285995,-0.45033444,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.059,116.449,-5.000],[0.00000000,0.89370931,-0.44864648,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[232.747,116.425,-5.000],[0.00000000,0.89370931,-0.44864648,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[227.725,116.036,-5.000],[0.00000000,0.89466156,-0.44674454,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.706,115.604,-5.000],[0.00000000,0.89560977,-0.44484058,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[222.395,115.578,-5.000],[0.00000000,0.89560977,-0.44484058,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[217.687,115.173,-5.000],[0.00000000,0.89668002,-0.44267927,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.983,114.722,-5.000],[0.00000000,0.89774506,-0.44051538,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[212.674,114.692,-5.000],[0.00000000,0.89774506,-0.44051538,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[208.278,114.272,-5.000],[0.00000000,0.89895629,-0.43803835,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.888,113.802,-5.000],[0.00000000,0.90016067,-0.43555799,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[203.581,113.769,-5.000],[0.00000000,0.90016067,-0.43555799,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[199.498,113.333,-5.000],[0.00000000,0.90154205,-0.43269149,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.421,112.844,-5.000],[0.00000000,0.90291430,-0.42982062,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[195.116,112.808,-5.000],[0.00000000,0.90291430,-0.42982062,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.343,112.356,-5.000],[0.00000000,0.90450343,-0.42646635,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.578,111.848,-5.000],[0.00000000,0.90608009,-0.42310621,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.813,111.340,-5.000],[0.00000000,0.90696491,-0.42120618,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.052,110.801,-5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.201,109.818,-5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.282,108.682,0.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.282,108.682,5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.282,108.682,6.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.282,108.682,15.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_194()
    MoveL [[249.900,127.018,6.000],[0.00000000,0.89302689,-0.45000330,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,127.018,5.000],[0.00000000,0.89302689,-0.45000330,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,127.018,0.000],[0.00000000,0.89302689,-0.45000330,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.487,126.987,-0.259],[0.00000000,0.89302689,-0.45000330,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[249.073,126.957,-0.518],[0.00000000,0.89251778,-0.45101220,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[248.660,126.928,-0.777],[0.00000000,0.89200754,-0.45202053,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[243.082,126.538,-4.272],[0.00000000,0.89200754,-0.45202053,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[241.920,126.457,-5.000],[0.00000000,0.89219227,-0.45165580,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[237.708,126.162,-5.000],[0.00000000,0.89286011,-0.45033413,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.337,125.746,-5.000],[0.00000000,0.89370949,-0.44864612,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[232.030,125.723,-5.000],[0.00000000,0.89370949,-0.44864612,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[226.966,125.330,-5.000],[0.00000000,0.89466179,-0.44674410,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.905,124.895,-5.000],[0.00000000,0.89561003,-0.44484005,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[221.601,124.869,-5.000],[0.00000000,0.89561003,-0.44484005,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[216.844,124.459,-5.000],[0.00000000,0.89668034,-0.44267862,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.092,124.004,-5.000],[0.00000000,0.89774544,-0.44051461,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[211.790,123.975,-5.000],[0.00000000,0.89774544,-0.44051461,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[207.340,123.549,-5.000],[0.00000000,0.89895676,-0.43803738,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.895,123.074,-5.000],[0.00000000,0.90016124,-0.43555682,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[202.596,123.042,-5.000],[0.00000000,0.90016124,-0.43555682,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[198.450,122.599,-5.000],[0.00000000,0.90154277,-0.43269000,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.309,122.103,-5.000],[0.00000000,0.90291517,-0.42981880,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[194.015,122.067,-5.000],[0.00000000,0.90291517,-0.42981880,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[190.168,121.606,-5.000],[0.00000000,0.90450454,-0.42646399,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.329,121.089,-5.000],[0.00000000,0.90608145,-0.42310331,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.489,120.571,-5.000],[0.00000000,0.90696559,-0.42120473,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.654,120.020,-5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[177.255,119.820,-5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[169.336,118.684,0.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[169.336,118.684,5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.336,118.684,6.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.336,118.684,15.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_195()
    MoveL [[188.395,117.782,6.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.395,117.782,5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.395,117.782,0.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.461,112.348,-4.643],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[193.850,111.931,-5.000],[0.00000000,0.61002149,-0.79238487,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[197.456,108.063,-5.000],[0.00000000,0.60577481,-0.79563615,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.348,103.684,-5.000],[0.00000000,0.60104954,-0.79921177,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.241,99.305,-5.000],[0.00000000,0.59207449,-0.80588324,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.933,94.757,-5.000],[0.00000000,0.58302540,-0.81245393,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[209.096,94.557,-5.000],[0.00000000,0.58302540,-0.81245393,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[212.877,89.899,-5.000],[0.00000000,0.57460595,-0.81843020,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.463,85.088,-5.000],[0.00000000,0.56612525,-0.82431923,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[216.787,84.655,-5.000],[0.00000000,0.56612525,-0.82431923,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[220.373,79.845,-5.000],[0.00000000,0.55824353,-0.82967714,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.773,74.901,-5.000],[0.00000000,0.55031110,-0.83495970,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[224.332,74.088,-5.000],[0.00000000,0.55031110,-0.83495970,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[227.732,69.144,-5.000],[0.00000000,0.54294260,-0.83976981,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.956,64.084,-5.000],[0.00000000,0.53553206,-0.84451490,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[231.738,62.858,-5.000],[0.00000000,0.53553206,-0.84451490,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[234.962,57.798,-5.000],[0.00000000,0.52864837,-0.84884091,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.020,52.636,-5.000],[0.00000000,0.52172974,-0.85311083,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[239.008,50.968,-5.000],[0.00000000,0.52172974,-0.85311083,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[242.065,45.806,-5.000],[0.00000000,0.51530049,-0.85700957,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.967,40.554,-5.000],[0.00000000,0.50884210,-0.86085987,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.161,38.392,-5.000],[0.00000000,0.50884210,-0.86085987,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[248.557,34.055,-1.904],[0.00000000,0.50884210,-0.86085987,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[249.048,33.166,-1.269],[0.00000000,0.49334900,-0.86983145,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[249.474,32.245,-0.635],[0.00000000,0.47769777,-0.87852424,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[249.900,31.323,0.000],[0.00000000,0.47769777,-0.87852424,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,31.323,5.000],[0.00000000,0.47769777,-0.87852424,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,31.323,6.000],[0.00000000,0.47769777,-0.87852424,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,31.323,15.000],[0.00000000,0.47769777,-0.87852424,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_196()
    MoveL [[177.870,115.398,6.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[177.870,115.398,5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[177.870,115.398,0.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.325,109.546,-5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.788,105.831,-5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.635,101.704,-5.000],[0.00000000,0.60577148,-0.79563868,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.383,97.488,-5.000],[0.00000000,0.60104287,-0.79921678,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.131,93.271,-5.000],[0.00000000,0.59206832,-0.80588778,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.687,88.891,-5.000],[0.00000000,0.58301973,-0.81245800,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[201.824,88.723,-5.000],[0.00000000,0.58301973,-0.81245800,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[205.516,84.175,-5.000],[0.00000000,0.57460074,-0.81843387,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.017,79.479,-5.000],[0.00000000,0.56612050,-0.82432250,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[209.204,79.228,-5.000],[0.00000000,0.56612050,-0.82432250,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[212.790,74.418,-5.000],[0.00000000,0.55823917,-0.82968008,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.190,69.474,-5.000],[0.00000000,0.55030714,-0.83496230,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[216.556,68.942,-5.000],[0.00000000,0.55030714,-0.83496230,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[219.956,63.999,-5.000],[0.00000000,0.54293899,-0.83977215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.180,58.939,-5.000],[0.00000000,0.53552879,-0.84451697,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[223.791,57.979,-5.000],[0.00000000,0.53552879,-0.84451697,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[227.016,52.919,-5.000],[0.00000000,0.52864539,-0.84884277,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.073,47.756,-5.000],[0.00000000,0.52172704,-0.85311247,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[230.913,46.339,-5.000],[0.00000000,0.52172704,-0.85311247,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[233.971,41.177,-5.000],[0.00000000,0.51529803,-0.85701105,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.872,35.925,-5.000],[0.00000000,0.50883989,-0.86086118,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.921,34.026,-5.000],[0.00000000,0.50883989,-0.86086118,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.822,28.774,-5.000],[0.00000000,0.50283441,-0.86438276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.576,23.443,-5.000],[0.00000000,0.49680455,-0.86786245,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.304,18.164,-5.000],[0.00000000,0.49680455,-0.86786245,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[246.437,17.905,-5.000],[0.00000000,0.49584305,-0.86841216,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[247.572,15.709,-3.454],[0.00000000,0.48764214,-0.87304361,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[248.736,13.202,-1.727],[0.00000000,0.47842570,-0.87812803,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,10.695,0.000],[0.00000000,0.47842570,-0.87812803,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,10.695,5.000],[0.00000000,0.47842570,-0.87812803,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,10.695,6.000],[0.00000000,0.47842570,-0.87812803,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,10.695,15.000],[0.00000000,0.47842570,-0.87812803,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_197()
    MoveL [[171.049,109.039,6.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.049,109.039,5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.049,109.039,0.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[176.504,103.188,-5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.116,99.314,-5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.815,95.346,-5.000],[0.00000000,0.60576790,-0.79564141,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.419,91.291,-5.000],[0.00000000,0.60103566,-0.79922220,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.022,87.237,-5.000],[0.00000000,0.59206167,-0.80589266,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.441,83.025,-5.000],[0.00000000,0.58301366,-0.81246235,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[194.588,82.844,-5.000],[0.00000000,0.58301366,-0.81246235,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[198.154,78.452,-5.000],[0.00000000,0.57459517,-0.81843777,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.535,73.916,-5.000],[0.00000000,0.56611544,-0.82432597,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[201.680,73.721,-5.000],[0.00000000,0.56611544,-0.82432597,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[205.207,68.991,-5.000],[0.00000000,0.55823455,-0.82968318,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.550,64.129,-5.000],[0.00000000,0.55030297,-0.83496506,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[208.779,63.797,-5.000],[0.00000000,0.55030297,-0.83496506,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[212.179,58.853,-5.000],[0.00000000,0.54293518,-0.83977461,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.403,53.793,-5.000],[0.00000000,0.53552536,-0.84451915,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[215.845,53.099,-5.000],[0.00000000,0.53552536,-0.84451915,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[219.069,48.039,-5.000],[0.00000000,0.52864226,-0.84884472,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.127,42.877,-5.000],[0.00000000,0.52172423,-0.85311420,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[222.818,41.711,-5.000],[0.00000000,0.52172423,-0.85311420,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[225.876,36.548,-5.000],[0.00000000,0.51529547,-0.85701259,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.777,31.296,-5.000],[0.00000000,0.50883759,-0.86086254,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[229.696,29.633,-5.000],[0.00000000,0.50883759,-0.86086254,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[232.597,24.381,-5.000],[0.00000000,0.50283231,-0.86438398,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.351,19.050,-5.000],[0.00000000,0.49680267,-0.86786353,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.478,16.869,-5.000],[0.00000000,0.49680267,-0.86786353,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.232,11.538,-5.000],[0.00000000,0.49193597,-0.87063138,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.308,7.288,-5.000],[0.00000000,0.48808853,-0.87279412,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[241.866,6.147,-4.206],[0.00000000,0.48705385,-0.87337194,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[244.820,0.100,0.000],[0.00000000,0.48705385,-0.87337194,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[244.820,0.100,5.000],[0.00000000,0.48705385,-0.87337194,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.820,0.100,6.000],[0.00000000,0.48705385,-0.87337194,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.820,0.100,15.000],[0.00000000,0.48705385,-0.87337194,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_198()
    MoveL [[167.933,98.707,6.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.933,98.707,5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.933,98.707,0.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.388,92.855,-5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[173.443,92.796,-5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[176.994,88.987,-5.000],[0.00000000,0.60576401,-0.79564437,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.454,85.095,-5.000],[0.00000000,0.60102786,-0.79922807,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.913,81.202,-5.000],[0.00000000,0.59205451,-0.80589792,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.196,77.159,-5.000],[0.00000000,0.58300715,-0.81246702,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[187.353,76.965,-5.000],[0.00000000,0.58300715,-0.81246702,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[190.792,72.728,-5.000],[0.00000000,0.57458922,-0.81844195,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.054,68.353,-5.000],[0.00000000,0.56611006,-0.82432967,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[194.208,68.146,-5.000],[0.00000000,0.56611006,-0.82432967,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[197.624,63.564,-5.000],[0.00000000,0.55822965,-0.82968648,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.862,58.855,-5.000],[0.00000000,0.55029855,-0.83496797,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[201.013,58.636,-5.000],[0.00000000,0.55029855,-0.83496797,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[204.402,53.708,-5.000],[0.00000000,0.54293117,-0.83977720,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.616,48.663,-5.000],[0.00000000,0.53552175,-0.84452143,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[207.899,48.220,-5.000],[0.00000000,0.53552175,-0.84452143,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[211.123,43.159,-5.000],[0.00000000,0.52863899,-0.84884676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.181,37.997,-5.000],[0.00000000,0.52172129,-0.85311599,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[214.723,37.082,-5.000],[0.00000000,0.52172129,-0.85311599,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[217.781,31.919,-5.000],[0.00000000,0.51529280,-0.85701419,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.682,26.667,-5.000],[0.00000000,0.50883519,-0.86086395,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[221.470,25.240,-5.000],[0.00000000,0.50883519,-0.86086395,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[224.372,19.988,-5.000],[0.00000000,0.50283014,-0.86438525,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.125,14.658,-5.000],[0.00000000,0.49680072,-0.86786465,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.034,10.964,-5.000],[0.00000000,0.49680072,-0.86786465,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.892,7.367,-5.000],[0.00000000,0.49236072,-0.87039125,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[230.934,7.281,-5.000],[0.00000000,0.49225527,-0.87045089,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[232.676,3.734,-2.530],[0.00000000,0.48790787,-0.87289513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.460,0.100,0.000],[0.00000000,0.48790787,-0.87289513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[234.460,0.100,5.000],[0.00000000,0.48790787,-0.87289513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[234.460,0.100,6.000],[0.00000000,0.48790787,-0.87289513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[234.460,0.100,15.000],[0.00000000,0.48790787,-0.87289513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_199()
    MoveL [[246.868,0.100,6.000],[0.00000000,0.65966751,-0.75155756,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.868,0.100,5.000],[0.00000000,0.65966751,-0.75155756,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.868,0.100,0.000],[0.00000000,0.65966751,-0.75155756,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[245.761,3.081,-1.987],[0.00000000,0.65966751,-0.75155756,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[245.317,4.279,-2.786],[0.00000000,0.66530275,-0.74657367,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[244.836,5.463,-3.585],[0.00000000,0.67090034,-0.74154753,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[244.808,5.531,-3.631],[0.00000000,0.67090034,-0.74154753,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[244.355,6.647,-4.384],[0.00000000,0.67619206,-0.73672539,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[243.958,7.550,-5.000],[0.00000000,0.68049892,-0.73274908,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[243.871,7.750,-5.000],[0.00000000,0.68144912,-0.73186549,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[243.841,7.817,-5.000],[0.00000000,0.68144912,-0.73186549,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[243.386,8.853,-5.000],[0.00000000,0.68727192,-0.72640024,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[242.898,9.874,-5.000],[0.00000000,0.69305089,-0.72088866,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[242.866,9.939,-5.000],[0.00000000,0.69305089,-0.72088866,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[242.409,10.895,-5.000],[0.00000000,0.69947130,-0.71466069,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[241.918,11.834,-5.000],[0.00000000,0.70583575,-0.70837553,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[241.885,11.897,-5.000],[0.00000000,0.70583575,-0.70837553,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[241.427,12.772,-5.000],[0.00000000,0.71292607,-0.70123920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[240.935,13.628,-5.000],[0.00000000,0.71994424,-0.69403191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[240.899,13.690,-5.000],[0.00000000,0.71994424,-0.69403191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[240.603,14.205,-5.000],[0.00000000,0.72503967,-0.68870711,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[240.442,14.484,-4.799],[0.00000000,0.72778016,-0.68581050,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[239.950,15.257,-4.226],[0.00000000,0.73552220,-0.67750062,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[239.457,16.030,-3.653],[0.00000000,0.73974069,-0.67289205,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[238.945,16.790,-3.080],[0.00000000,0.74393030,-0.66825722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[236.192,20.879,0.000],[0.00000000,0.74393030,-0.66825722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[236.192,20.879,5.000],[0.00000000,0.74393030,-0.66825722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.192,20.879,6.000],[0.00000000,0.74393030,-0.66825722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.192,20.879,15.000],[0.00000000,0.74393030,-0.66825722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_200()
    MoveL [[249.900,8.402,6.000],[0.00000000,0.60572973,-0.79567047,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,8.402,5.000],[0.00000000,0.60572973,-0.79567047,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,8.402,0.000],[0.00000000,0.60572973,-0.79567047,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.841,8.670,-0.172],[0.00000000,0.60572973,-0.79567047,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[249.812,8.804,-0.257],[0.00000000,0.62524928,-0.78042510,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[249.782,8.939,-0.343],[0.00000000,0.64438527,-0.76470100,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[249.727,9.064,-0.429],[0.00000000,0.66312598,-0.74850781,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[249.672,9.190,-0.515],[0.00000000,0.68145990,-0.73185545,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[249.236,10.180,-1.191],[0.00000000,0.68145990,-0.73185545,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[248.741,11.307,-1.960],[0.00000000,0.68728461,-0.72638823,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[248.210,12.418,-2.730],[0.00000000,0.69306546,-0.72087465,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[248.184,12.472,-2.768],[0.00000000,0.69306546,-0.72087465,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[247.678,13.529,-3.499],[0.00000000,0.69948852,-0.71464383,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[247.136,14.566,-4.231],[0.00000000,0.70585557,-0.70835578,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[247.109,14.617,-4.267],[0.00000000,0.70585557,-0.70835578,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[246.593,15.604,-4.963],[0.00000000,0.71294955,-0.70121533,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[246.564,15.655,-5.000],[0.00000000,0.71332155,-0.70083691,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[246.037,16.569,-5.000],[0.00000000,0.71997131,-0.69400383,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[246.010,16.616,-5.000],[0.00000000,0.71997131,-0.69400383,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[245.500,17.502,-5.000],[0.00000000,0.72754005,-0.68606521,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[245.482,17.534,-4.977],[0.00000000,0.72781228,-0.68577641,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[244.913,18.427,-4.315],[0.00000000,0.73555924,-0.67746041,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[244.343,19.320,-3.653],[0.00000000,0.73975908,-0.67287183,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[243.752,20.198,-2.991],[0.00000000,0.74393030,-0.66825722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[241.079,24.168,0.000],[0.00000000,0.74393030,-0.66825722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.079,24.168,5.000],[0.00000000,0.74393030,-0.66825722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[241.079,24.168,6.000],[0.00000000,0.74393030,-0.66825722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[241.079,24.168,15.000],[0.00000000,0.74393030,-0.66825722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_201()
    MoveL [[48.562,0.100,6.000],[0.00000000,0.80055160,-0.59926383,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.562,0.100,5.000],[0.00000000,0.80055160,-0.59926383,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.562,0.100,0.000],[0.00000000,0.80055160,-0.59926383,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[46.998,1.302,-1.233],[0.00000000,0.80055160,-0.59926383,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.435,2.504,-2.465],[0.00000000,0.78982705,-0.61332962,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.961,3.814,-3.698],[0.00000000,0.77885540,-0.62720353,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.402,5.197,-5.000],[0.00000000,0.77885540,-0.62720353,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.866,7.450,-5.000],[0.00000000,0.77885540,-0.62720353,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.380,11.434,-5.000],[0.00000000,0.77121205,-0.63657834,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.092,15.631,-5.000],[0.00000000,0.76345586,-0.64586001,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[29.816,16.880,-5.000],[0.00000000,0.76345586,-0.64586001,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[25.527,21.076,-5.000],[0.00000000,0.75601294,-0.65455667,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.436,25.465,-5.000],[0.00000000,0.74847097,-0.66316756,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.863,28.225,-5.000],[0.00000000,0.74847097,-0.66316756,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.876,31.428,-5.000],[0.00000000,0.74482327,-0.66726179,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[15.371,31.994,-5.000],[0.00000000,0.74418883,-0.66796930,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[12.961,34.696,-2.737],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.045,37.964,0.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[10.045,37.964,5.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[10.045,37.964,6.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[10.045,37.964,15.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_202()
    MoveL [[60.025,0.100,6.000],[0.00000000,0.79644067,-0.60471668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.025,0.100,5.000],[0.00000000,0.79644067,-0.60471668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.025,0.100,0.000],[0.00000000,0.79644067,-0.60471668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[54.765,4.260,-4.191],[0.00000000,0.79644067,-0.60471668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[53.750,5.062,-5.000],[0.00000000,0.79457533,-0.60716558,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[50.059,7.982,-5.000],[0.00000000,0.78772696,-0.61602454,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.573,11.966,-5.000],[0.00000000,0.77885272,-0.62720685,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[44.756,12.691,-5.000],[0.00000000,0.77885272,-0.62720685,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[40.270,16.676,-5.000],[0.00000000,0.77120942,-0.63658152,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.982,20.872,-5.000],[0.00000000,0.76345329,-0.64586305,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[34.947,21.885,-5.000],[0.00000000,0.76345329,-0.64586305,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[30.659,26.082,-5.000],[0.00000000,0.75601045,-0.65455954,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.567,30.470,-5.000],[0.00000000,0.74846856,-0.66317027,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.084,32.061,-5.000],[0.00000000,0.74846856,-0.66317027,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.225,36.200,-5.000],[0.00000000,0.74482206,-0.66726314,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.016,38.676,-5.000],[0.00000000,0.74267349,-0.66965371,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.458,40.423,-3.537],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.690,44.646,0.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[13.690,44.646,5.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.690,44.646,6.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.690,44.646,15.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_203()
    MoveL [[71.336,0.419,6.000],[0.00000000,0.80253234,-0.59660861,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.336,0.419,5.000],[0.00000000,0.80253234,-0.59660861,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.336,0.419,0.000],[0.00000000,0.80253234,-0.59660861,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[67.846,3.065,-2.737],[0.00000000,0.80253234,-0.59660861,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.961,5.253,-5.000],[0.00000000,0.79926080,-0.60098434,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[64.357,5.712,-5.000],[0.00000000,0.79857193,-0.60189938,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[60.938,8.449,-5.000],[0.00000000,0.79457664,-0.60716386,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.366,9.709,-5.000],[0.00000000,0.79457664,-0.60716386,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.683,13.459,-5.000],[0.00000000,0.78677712,-0.61723720,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.196,17.444,-5.000],[0.00000000,0.77884989,-0.62721037,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[49.646,17.932,-5.000],[0.00000000,0.77884989,-0.62721037,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[45.160,21.917,-5.000],[0.00000000,0.77120665,-0.63658487,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.872,26.113,-5.000],[0.00000000,0.76345059,-0.64586624,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[40.078,26.890,-5.000],[0.00000000,0.76345059,-0.64586624,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[35.790,31.087,-5.000],[0.00000000,0.75600784,-0.65456256,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.699,35.476,-5.000],[0.00000000,0.74846605,-0.66317311,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.560,37.769,-5.000],[0.00000000,0.74846605,-0.66317311,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.574,40.972,-5.000],[0.00000000,0.74482080,-0.66726455,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[26.069,41.538,-5.000],[0.00000000,0.74418678,-0.66797158,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[23.658,44.240,-2.737],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.743,47.508,0.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.743,47.508,5.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.743,47.508,6.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.743,47.508,15.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_204()
    MoveL [[0.100,234.202,6.000],[0.00000000,0.68959555,-0.72419471,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,234.202,5.000],[0.00000000,0.68959555,-0.72419471,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,234.202,0.000],[0.00000000,0.68959555,-0.72419471,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.303,233.893,-0.231],[0.00000000,0.68959555,-0.72419471,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[0.404,233.739,-0.346],[0.00000000,0.70181399,-0.71236025,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[0.505,233.584,-0.462],[0.00000000,0.71382935,-0.70031968,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[0.627,233.445,-0.577],[0.00000000,0.72563818,-0.68807647,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[0.748,233.306,-0.693],[0.00000000,0.73723705,-0.67563417,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[2.140,231.709,-2.017],[0.00000000,0.73723705,-0.67563417,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.719,229.897,-3.519],[0.00000000,0.74269061,-0.66963472,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.333,228.162,-5.000],[0.00000000,0.74802056,-0.66367556,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[5.356,228.137,-5.000],[0.00000000,0.74809535,-0.66359125,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[5.383,228.108,-5.000],[0.00000000,0.74809535,-0.66359125,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[6.993,226.377,-5.000],[0.00000000,0.75366856,-0.65725466,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.660,224.702,-5.000],[0.00000000,0.75918811,-0.65087127,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[8.686,224.676,-5.000],[0.00000000,0.75918811,-0.65087127,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[10.328,223.027,-5.000],[0.00000000,0.76486709,-0.64418812,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.026,221.436,-5.000],[0.00000000,0.77048725,-0.63745541,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[12.051,221.413,-5.000],[0.00000000,0.77048725,-0.63745541,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[13.724,219.846,-5.000],[0.00000000,0.77625522,-0.63041878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.453,218.341,-5.000],[0.00000000,0.78195893,-0.62332996,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[15.476,218.320,-5.000],[0.00000000,0.78195893,-0.62332996,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[17.182,216.836,-5.000],[0.00000000,0.78779612,-0.61593609,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.941,215.417,-5.000],[0.00000000,0.79356341,-0.60848756,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[18.964,215.399,-5.000],[0.00000000,0.79356341,-0.60848756,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[20.701,213.998,-5.000],[0.00000000,0.79944713,-0.60073645,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.492,212.665,-5.000],[0.00000000,0.80525515,-0.59292845,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[22.513,212.650,-5.000],[0.00000000,0.80525515,-0.59292845,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[24.283,211.333,-5.000],[0.00000000,0.81115989,-0.58482445,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.105,210.087,-5.000],[0.00000000,0.81698308,-0.57666164,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[26.123,210.075,-5.000],[0.00000000,0.81698308,-0.57666164,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[27.926,208.842,-5.000],[0.00000000,0.82288083,-0.56821399,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.779,207.685,-5.000],[0.00000000,0.82869124,-0.55970602,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[29.795,207.675,-5.000],[0.00000000,0.82869124,-0.55970602,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[31.631,206.528,-5.000],[0.00000000,0.83455195,-0.55092925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.514,205.460,-5.000],[0.00000000,0.84031971,-0.54209113,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.397,204.391,-5.000],[0.00000000,0.84321325,-0.53757922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[36.065,204.031,-5.000],[0.00000000,0.84422201,-0.53599366,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[37.302,203.363,-4.121],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[43.105,200.233,0.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.105,200.233,5.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.105,200.233,6.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.105,200.233,15.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_205()
    MoveL [[0.100,245.750,6.000],[0.00000000,0.71052788,-0.70366905,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,245.750,5.000],[0.00000000,0.71052788,-0.70366905,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,245.750,0.000],[0.00000000,0.71052788,-0.70366905,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.546,243.805,-1.515],[0.00000000,0.71052788,-0.70366905,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.967,241.894,-3.003],[0.00000000,0.71862881,-0.69539387,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.475,240.051,-4.491],[0.00000000,0.72663337,-0.68702543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[4.506,240.013,-4.522],[0.00000000,0.72663337,-0.68702543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[4.990,239.421,-5.000],[0.00000000,0.72838351,-0.68516966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[5.983,238.208,-5.000],[0.00000000,0.73195607,-0.68135183,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[7.515,236.451,-5.000],[0.00000000,0.73723447,-0.67563699,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[7.546,236.415,-5.000],[0.00000000,0.73723447,-0.67563699,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[9.047,234.693,-5.000],[0.00000000,0.74268796,-0.66963766,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.603,233.020,-5.000],[0.00000000,0.74809264,-0.66359431,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[10.633,232.987,-5.000],[0.00000000,0.74809264,-0.66359431,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[12.159,231.347,-5.000],[0.00000000,0.75366580,-0.65725784,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.739,229.759,-5.000],[0.00000000,0.75918529,-0.65087456,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[13.769,229.729,-5.000],[0.00000000,0.75918529,-0.65087456,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[15.320,228.171,-5.000],[0.00000000,0.76486424,-0.64419150,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.924,226.668,-5.000],[0.00000000,0.77048436,-0.63745890,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[16.953,226.641,-5.000],[0.00000000,0.77048436,-0.63745890,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[18.529,225.165,-5.000],[0.00000000,0.77625232,-0.63042235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.158,223.747,-5.000],[0.00000000,0.78195602,-0.62333361,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[20.185,223.724,-5.000],[0.00000000,0.78195602,-0.62333361,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[21.786,222.329,-5.000],[0.00000000,0.78779323,-0.61593979,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.439,220.996,-5.000],[0.00000000,0.79356054,-0.60849131,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[23.465,220.976,-5.000],[0.00000000,0.79356054,-0.60849131,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[25.092,219.663,-5.000],[0.00000000,0.79944430,-0.60074022,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.770,218.416,-5.000],[0.00000000,0.80525236,-0.59293223,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[26.793,218.398,-5.000],[0.00000000,0.80525236,-0.59293223,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[28.447,217.168,-5.000],[0.00000000,0.81115718,-0.58482820,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.148,216.005,-5.000],[0.00000000,0.81698045,-0.57666537,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[30.170,215.990,-5.000],[0.00000000,0.81698045,-0.57666537,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[31.849,214.842,-5.000],[0.00000000,0.82287832,-0.56821763,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.575,213.764,-5.000],[0.00000000,0.82868884,-0.55970958,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[33.594,213.752,-5.000],[0.00000000,0.82868884,-0.55970958,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[35.301,212.686,-5.000],[0.00000000,0.83454969,-0.55093268,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.050,211.693,-5.000],[0.00000000,0.84031758,-0.54209442,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.800,210.700,-5.000],[0.00000000,0.84321219,-0.53758088,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.571,209.745,-5.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[41.720,209.125,-5.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[48.761,205.326,0.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[48.761,205.326,5.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.761,205.326,6.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.761,205.326,15.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_206()
    MoveL [[5.774,249.900,6.000],[0.00000000,0.72098760,-0.69294797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.774,249.900,5.000],[0.00000000,0.72098760,-0.69294797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.774,249.900,0.000],[0.00000000,0.72098760,-0.69294797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[7.178,248.125,-1.415],[0.00000000,0.72098760,-0.69294797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.583,246.349,-2.830],[0.00000000,0.72381520,-0.68999388,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.016,244.597,-4.245],[0.00000000,0.72663071,-0.68702825,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[10.056,244.549,-4.284],[0.00000000,0.72663071,-0.68702825,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[10.782,243.662,-5.000],[0.00000000,0.72938715,-0.68410115,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[11.460,242.832,-5.000],[0.00000000,0.73195331,-0.68135479,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[12.917,241.160,-5.000],[0.00000000,0.73723162,-0.67564009,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[12.951,241.121,-5.000],[0.00000000,0.73723162,-0.67564009,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[14.374,239.488,-5.000],[0.00000000,0.74268503,-0.66964090,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.850,237.902,-5.000],[0.00000000,0.74808963,-0.66359770,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[15.883,237.866,-5.000],[0.00000000,0.74808963,-0.66359770,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[17.325,236.316,-5.000],[0.00000000,0.75366272,-0.65726136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.819,234.816,-5.000],[0.00000000,0.75918215,-0.65087823,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[18.851,234.783,-5.000],[0.00000000,0.75918215,-0.65087823,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[20.312,233.315,-5.000],[0.00000000,0.76486105,-0.64419529,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.823,231.900,-5.000],[0.00000000,0.77048112,-0.63746281,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[21.855,231.870,-5.000],[0.00000000,0.77048112,-0.63746281,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[23.334,230.484,-5.000],[0.00000000,0.77624906,-0.63042637,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.863,229.154,-5.000],[0.00000000,0.78195273,-0.62333773,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[24.893,229.127,-5.000],[0.00000000,0.78195273,-0.62333773,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[26.391,227.823,-5.000],[0.00000000,0.78778995,-0.61594398,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[27.937,226.576,-5.000],[0.00000000,0.79355726,-0.60849558,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[27.966,226.553,-5.000],[0.00000000,0.79355726,-0.60849558,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[29.483,225.329,-5.000],[0.00000000,0.79944107,-0.60074452,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[31.047,224.166,-5.000],[0.00000000,0.80524917,-0.59293656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[31.074,224.146,-5.000],[0.00000000,0.80524917,-0.59293656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[32.610,223.003,-5.000],[0.00000000,0.81115407,-0.58483251,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[34.191,221.922,-5.000],[0.00000000,0.81697742,-0.57666966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[34.216,221.905,-5.000],[0.00000000,0.81697742,-0.57666966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[35.772,220.841,-5.000],[0.00000000,0.82287541,-0.56822184,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[37.371,219.842,-5.000],[0.00000000,0.82868605,-0.55971371,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[37.393,219.829,-5.000],[0.00000000,0.82868605,-0.55971371,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[38.970,218.844,-5.000],[0.00000000,0.83454706,-0.55093666,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[40.587,217.926,-5.000],[0.00000000,0.84031511,-0.54209825,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[42.203,217.009,-5.000],[0.00000000,0.84321097,-0.53758280,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[42.871,216.648,-5.000],[0.00000000,0.84438637,-0.53573470,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[43.839,216.126,-4.313],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[49.912,212.850,0.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.912,212.850,5.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.912,212.850,6.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.912,212.850,15.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_207()
    MoveL [[138.381,122.166,6.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.381,122.166,5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.381,122.166,0.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.063,117.602,-4.555],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[144.618,117.156,-5.000],[0.00000000,0.66568344,-0.74623425,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[148.741,113.845,-5.000],[0.00000000,0.66495140,-0.74688663,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.402,110.067,-5.000],[0.00000000,0.66412000,-0.74762599,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[154.133,109.474,-5.000],[0.00000000,0.66412000,-0.74762599,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[158.794,105.696,-5.000],[0.00000000,0.66232435,-0.74921722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.419,101.874,-5.000],[0.00000000,0.66052489,-0.75080415,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[163.782,101.573,-5.000],[0.00000000,0.66052489,-0.75080415,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[168.261,97.871,-5.000],[0.00000000,0.65852396,-0.75255976,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.700,94.122,-5.000],[0.00000000,0.65651836,-0.75431005,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[172.953,93.908,-5.000],[0.00000000,0.65651836,-0.75431005,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[177.139,90.372,-5.000],[0.00000000,0.65427550,-0.75625629,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.283,86.786,-5.000],[0.00000000,0.65202687,-0.75819586,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[181.534,86.570,-5.000],[0.00000000,0.65202687,-0.75819586,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[185.428,83.201,-5.000],[0.00000000,0.64949639,-0.76036468,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.276,79.780,-5.000],[0.00000000,0.64695869,-0.76252505,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[189.525,79.559,-5.000],[0.00000000,0.64695869,-0.76252505,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[193.124,76.360,-5.000],[0.00000000,0.64408288,-0.76495571,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.675,73.107,-5.000],[0.00000000,0.64119794,-0.76737553,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[196.921,72.881,-5.000],[0.00000000,0.64119794,-0.76737553,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[200.226,69.854,-5.000],[0.00000000,0.63790302,-0.77011670,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.478,66.770,-5.000],[0.00000000,0.63459639,-0.77284373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[203.722,66.539,-5.000],[0.00000000,0.63459639,-0.77284373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[206.730,63.687,-5.000],[0.00000000,0.63078669,-0.77595628,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.682,60.776,-5.000],[0.00000000,0.62696173,-0.77905006,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[209.923,60.538,-5.000],[0.00000000,0.62696173,-0.77905006,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[212.633,57.865,-5.000],[0.00000000,0.62251125,-0.78261085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.281,55.131,-5.000],[0.00000000,0.61804055,-0.78614622,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.930,52.397,-5.000],[0.00000000,0.61551575,-0.78812459,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.543,49.630,-5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[221.560,48.553,-5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[227.052,42.736,0.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[227.052,42.736,5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.052,42.736,6.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.052,42.736,15.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_208()
    MoveL [[139.985,132.838,6.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.985,132.838,5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.985,132.838,0.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.222,127.829,-5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.902,124.872,-5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.580,121.115,-5.000],[0.00000000,0.66495126,-0.74688675,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.241,117.337,-5.000],[0.00000000,0.66411973,-0.74762624,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[160.039,116.691,-5.000],[0.00000000,0.66411973,-0.74762624,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[164.700,112.913,-5.000],[0.00000000,0.66232403,-0.74921752,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.324,109.090,-5.000],[0.00000000,0.66052451,-0.75080448,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[169.720,108.763,-5.000],[0.00000000,0.66052451,-0.75080448,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[174.239,105.028,-5.000],[0.00000000,0.65852351,-0.75256016,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.718,101.244,-5.000],[0.00000000,0.65651783,-0.75431050,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[178.966,101.035,-5.000],[0.00000000,0.65651783,-0.75431050,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[183.197,97.461,-5.000],[0.00000000,0.65427487,-0.75625683,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.386,93.837,-5.000],[0.00000000,0.65202614,-0.75819649,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[187.631,93.625,-5.000],[0.00000000,0.65202614,-0.75819649,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.574,90.213,-5.000],[0.00000000,0.64949549,-0.76036544,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.472,86.749,-5.000],[0.00000000,0.64695763,-0.76252595,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[195.714,86.534,-5.000],[0.00000000,0.64695763,-0.76252595,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[199.370,83.285,-5.000],[0.00000000,0.64408157,-0.76495682,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.976,79.981,-5.000],[0.00000000,0.64119638,-0.76737683,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[203.214,79.762,-5.000],[0.00000000,0.64119638,-0.76737683,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[206.582,76.677,-5.000],[0.00000000,0.63790107,-0.77011832,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.896,73.535,-5.000],[0.00000000,0.63459404,-0.77284566,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[210.130,73.312,-5.000],[0.00000000,0.63459404,-0.77284566,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[213.210,70.392,-5.000],[0.00000000,0.63078369,-0.77595872,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.232,67.412,-5.000],[0.00000000,0.62695808,-0.77905299,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[216.462,67.185,-5.000],[0.00000000,0.62695808,-0.77905299,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[219.253,64.432,-5.000],[0.00000000,0.62250651,-0.78261462,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.982,61.616,-5.000],[0.00000000,0.61803470,-0.78615082,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.710,58.799,-5.000],[0.00000000,0.61551282,-0.78812687,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.402,55.948,-5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.070,51.004,-5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.562,45.187,0.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[237.562,45.187,5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[237.562,45.187,6.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[237.562,45.187,15.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_209()
    MoveL [[145.824,140.108,6.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.824,140.108,5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.824,140.108,0.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[152.061,135.099,-5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.742,132.142,-5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.420,128.385,-5.000],[0.00000000,0.66495113,-0.74688687,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.081,124.607,-5.000],[0.00000000,0.66411945,-0.74762648,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[165.944,123.907,-5.000],[0.00000000,0.66411945,-0.74762648,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[170.605,120.129,-5.000],[0.00000000,0.66232370,-0.74921780,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.230,116.307,-5.000],[0.00000000,0.66052414,-0.75080481,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[175.657,115.953,-5.000],[0.00000000,0.66052414,-0.75080481,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[180.217,112.184,-5.000],[0.00000000,0.65852306,-0.75256055,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.736,108.367,-5.000],[0.00000000,0.65651732,-0.75431095,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[184.979,108.162,-5.000],[0.00000000,0.65651732,-0.75431095,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[189.255,104.550,-5.000],[0.00000000,0.65427425,-0.75625737,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.488,100.887,-5.000],[0.00000000,0.65202541,-0.75819711,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[193.728,100.680,-5.000],[0.00000000,0.65202541,-0.75819711,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[197.721,97.225,-5.000],[0.00000000,0.64949461,-0.76036619,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.668,93.717,-5.000],[0.00000000,0.64695659,-0.76252683,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[201.904,93.508,-5.000],[0.00000000,0.64695659,-0.76252683,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[205.615,90.209,-5.000],[0.00000000,0.64408030,-0.76495789,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.276,86.855,-5.000],[0.00000000,0.64119486,-0.76737810,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[209.507,86.643,-5.000],[0.00000000,0.64119486,-0.76737810,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[212.938,83.500,-5.000],[0.00000000,0.63789918,-0.77011989,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.314,80.299,-5.000],[0.00000000,0.63459177,-0.77284752,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[216.539,80.086,-5.000],[0.00000000,0.63459177,-0.77284752,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[219.690,77.098,-5.000],[0.00000000,0.63078082,-0.77596105,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.782,74.048,-5.000],[0.00000000,0.62695460,-0.77905580,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[223.000,73.833,-5.000],[0.00000000,0.62695460,-0.77905580,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[225.874,70.999,-5.000],[0.00000000,0.62250201,-0.78261820,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.682,68.100,-5.000],[0.00000000,0.61802919,-0.78615515,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.490,65.201,-5.000],[0.00000000,0.61551006,-0.78812903,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.261,62.266,-5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.850,57.406,-5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.342,51.589,0.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[244.342,51.589,5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.342,51.589,6.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.342,51.589,15.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_210()
    MoveL [[155.899,143.976,6.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.899,143.976,5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.899,143.976,0.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[161.581,139.412,-4.555],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[162.136,138.967,-5.000],[0.00000000,0.66568339,-0.74623429,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[166.259,135.655,-5.000],[0.00000000,0.66495099,-0.74688699,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.920,131.877,-5.000],[0.00000000,0.66411918,-0.74762672,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[171.850,131.124,-5.000],[0.00000000,0.66411918,-0.74762672,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[176.511,127.346,-5.000],[0.00000000,0.66232338,-0.74921808,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.135,123.523,-5.000],[0.00000000,0.66052377,-0.75080513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[181.595,123.143,-5.000],[0.00000000,0.66052377,-0.75080513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[186.195,119.341,-5.000],[0.00000000,0.65852262,-0.75256093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.754,115.490,-5.000],[0.00000000,0.65651681,-0.75431139,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[190.993,115.288,-5.000],[0.00000000,0.65651681,-0.75431139,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[195.314,111.639,-5.000],[0.00000000,0.65427364,-0.75625789,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.591,107.938,-5.000],[0.00000000,0.65202470,-0.75819772,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[199.825,107.735,-5.000],[0.00000000,0.65202470,-0.75819772,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[203.868,104.237,-5.000],[0.00000000,0.64949375,-0.76036693,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.864,100.685,-5.000],[0.00000000,0.64695558,-0.76252769,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[208.093,100.482,-5.000],[0.00000000,0.64695558,-0.76252769,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[211.860,97.133,-5.000],[0.00000000,0.64407906,-0.76495893,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.577,93.728,-5.000],[0.00000000,0.64119340,-0.76737933,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[215.800,93.524,-5.000],[0.00000000,0.64119340,-0.76737933,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[219.293,90.324,-5.000],[0.00000000,0.63789735,-0.77012140,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.732,87.063,-5.000],[0.00000000,0.63458959,-0.77284931,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[222.947,86.859,-5.000],[0.00000000,0.63458959,-0.77284931,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[226.170,83.803,-5.000],[0.00000000,0.63077807,-0.77596329,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.332,80.684,-5.000],[0.00000000,0.62695127,-0.77905848,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[229.539,80.480,-5.000],[0.00000000,0.62695127,-0.77905848,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[232.494,77.566,-5.000],[0.00000000,0.62249775,-0.78262159,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.382,74.584,-5.000],[0.00000000,0.61802398,-0.78615924,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.270,71.603,-5.000],[0.00000000,0.61550744,-0.78813107,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.120,68.584,-5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[241.901,67.758,-5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[247.393,61.941,0.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[247.393,61.941,5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.393,61.941,6.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.393,61.941,15.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_211()
    MoveL [[228.245,76.797,6.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.245,76.797,5.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.245,76.797,0.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.777,72.450,-2.737],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.218,68.857,-5.000],[0.00000000,0.51059598,-0.85982076,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[229.310,68.103,-5.000],[0.00000000,0.51138528,-0.85935156,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[229.934,63.769,-5.000],[0.00000000,0.51593125,-0.85663000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.322,61.080,-5.000],[0.00000000,0.51593125,-0.85663000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.177,55.141,-5.000],[0.00000000,0.52458807,-0.85135618,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.273,49.242,-5.000],[0.00000000,0.53319100,-0.84599489,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[232.542,47.796,-5.000],[0.00000000,0.53319100,-0.84599489,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[233.637,41.897,-5.000],[0.00000000,0.54123510,-0.84087131,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.957,36.044,-5.000],[0.00000000,0.54922997,-0.83567125,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.724,32.643,-5.000],[0.00000000,0.54922997,-0.83567125,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.687,28.371,-5.000],[0.00000000,0.55302921,-0.83316186,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[236.868,27.634,-5.000],[0.00000000,0.55368648,-0.83272522,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[237.728,24.117,-2.737],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.769,19.863,0.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[238.769,19.863,5.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.769,19.863,6.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.769,19.863,15.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_212()
    MoveL [[235.049,80.209,6.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.049,80.209,5.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.049,80.209,0.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.737,74.592,-3.537],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.022,72.269,-5.000],[0.00000000,0.50871366,-0.86093578,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.425,68.975,-5.000],[0.00000000,0.51138681,-0.85935065,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.232,63.374,-5.000],[0.00000000,0.51593429,-0.85662816,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[237.394,62.248,-5.000],[0.00000000,0.51593429,-0.85662816,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[238.250,56.309,-5.000],[0.00000000,0.52459092,-0.85135443,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.346,50.410,-5.000],[0.00000000,0.53319366,-0.84599322,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[239.563,49.242,-5.000],[0.00000000,0.53319366,-0.84599322,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[240.658,43.342,-5.000],[0.00000000,0.54123757,-0.84086972,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.978,37.489,-5.000],[0.00000000,0.54923227,-0.83566974,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[242.405,35.596,-5.000],[0.00000000,0.54923227,-0.83566974,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[243.650,30.075,-5.000],[0.00000000,0.55303036,-0.83316110,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.439,26.852,-5.000],[0.00000000,0.55525208,-0.83168211,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.995,24.578,-3.537],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.340,19.081,0.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[246.340,19.081,5.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.340,19.081,6.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.340,19.081,15.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_213()
    MoveL [[242.475,78.541,6.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[242.475,78.541,5.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[242.475,78.541,0.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.008,74.194,-2.737],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.448,70.600,-5.000],[0.00000000,0.51059857,-0.85981923,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[243.540,69.847,-5.000],[0.00000000,0.51138841,-0.85934969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[244.165,65.512,-5.000],[0.00000000,0.51593748,-0.85662624,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.467,63.416,-5.000],[0.00000000,0.51593748,-0.85662624,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.322,57.477,-5.000],[0.00000000,0.52459390,-0.85135259,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.418,51.578,-5.000],[0.00000000,0.53319643,-0.84599147,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[246.718,49.963,-5.000],[0.00000000,0.53319643,-0.84599147,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[247.679,44.788,-5.000],[0.00000000,0.53929089,-0.84211955,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[248.213,42.316,-5.000],[0.00000000,0.54220796,-0.84024433,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[248.790,39.642,-3.290],[0.00000000,0.54535723,-0.83820373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,34.496,0.000],[0.00000000,0.54535723,-0.83820373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,34.496,5.000],[0.00000000,0.54535723,-0.83820373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,34.496,6.000],[0.00000000,0.54535723,-0.83820373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,34.496,15.000],[0.00000000,0.54535723,-0.83820373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_214()
    MoveL [[237.861,21.295,6.000],[0.00000000,0.30901743,-0.95105637,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[237.861,21.295,5.000],[0.00000000,0.30901743,-0.95105637,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[237.861,21.295,0.000],[0.00000000,0.30901743,-0.95105637,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.852,17.210,-2.845],[0.00000000,0.30901743,-0.95105637,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[235.282,16.050,-3.653],[0.00000000,0.30383716,-0.95272398,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[234.686,14.902,-4.461],[0.00000000,0.29864790,-0.95436336,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[234.657,14.845,-4.501],[0.00000000,0.29864790,-0.95436336,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[234.289,14.137,-5.000],[0.00000000,0.29142334,-0.95659419,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[234.091,13.755,-5.000],[0.00000000,0.28751632,-0.95777574,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[233.475,12.692,-5.000],[0.00000000,0.27634576,-0.96105828,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[233.155,12.141,-5.000],[0.00000000,0.27634576,-0.96105828,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[232.859,11.630,-5.000],[0.00000000,0.26726616,-0.96362275,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[232.544,11.130,-5.000],[0.00000000,0.25816277,-0.96610144,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[232.536,11.117,-5.000],[0.00000000,0.25816277,-0.96610144,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[232.228,10.631,-5.000],[0.00000000,0.25174573,-0.96779341,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[231.908,10.152,-5.000],[0.00000000,0.24531761,-0.96944276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[231.900,10.140,-5.000],[0.00000000,0.24531761,-0.96944276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[231.588,9.674,-5.000],[0.00000000,0.23859598,-0.97111892,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[231.263,9.216,-5.000],[0.00000000,0.23186290,-0.97274847,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[231.255,9.205,-5.000],[0.00000000,0.23186290,-0.97274847,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[230.939,8.759,-5.000],[0.00000000,0.22482701,-0.97439869,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[230.610,8.323,-5.000],[0.00000000,0.21777939,-0.97599802,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[230.601,8.312,-5.000],[0.00000000,0.21777939,-0.97599802,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[230.280,7.886,-5.000],[0.00000000,0.21042094,-0.97761088,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[229.947,7.471,-5.000],[0.00000000,0.20305055,-0.97916826,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[229.939,7.460,-5.000],[0.00000000,0.20305055,-0.97916826,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[229.613,7.055,-5.000],[0.00000000,0.19536301,-0.98073100,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[229.276,6.661,-5.000],[0.00000000,0.18766345,-0.98223339,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[229.267,6.651,-5.000],[0.00000000,0.18766345,-0.98223339,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[228.938,6.266,-5.000],[0.00000000,0.17964249,-0.98373196,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[228.596,5.892,-5.000],[0.00000000,0.17160957,-0.98516504,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[228.588,5.883,-5.000],[0.00000000,0.17160957,-0.98516504,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[228.254,5.518,-5.000],[0.00000000,0.16325356,-0.98658414,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[227.908,5.164,-5.000],[0.00000000,0.15488583,-0.98793238,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[227.900,5.156,-5.000],[0.00000000,0.15488583,-0.98793238,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[227.748,5.000,-5.000],[0.00000000,0.15095508,-0.98854062,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[227.563,4.810,-4.835],[0.00000000,0.14619635,-0.98925559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[227.213,4.477,-4.533],[0.00000000,0.13749557,-0.99050238,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[227.205,4.470,-4.526],[0.00000000,0.13749557,-0.99050238,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[226.863,4.144,-4.231],[0.00000000,0.12847788,-0.99171238,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[226.509,3.830,-3.935],[0.00000000,0.11944955,-0.99284027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[226.502,3.824,-3.929],[0.00000000,0.11944955,-0.99284027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[226.156,3.517,-3.640],[0.00000000,0.11011308,-0.99391907,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[225.798,3.223,-3.351],[0.00000000,0.10076688,-0.99491006,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[225.791,3.218,-3.345],[0.00000000,0.10076688,-0.99491006,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[225.440,2.930,-3.062],[0.00000000,0.09112565,-0.99583940,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[225.079,2.656,-2.778],[0.00000000,0.08147587,-0.99667531,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[224.718,2.382,-2.495],[0.00000000,0.07148999,-0.99744132,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[224.345,2.123,-2.211],[0.00000000,0.06149694,-0.99810727,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[221.443,0.100,0.000],[0.00000000,0.06149694,-0.99810727,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.443,0.100,5.000],[0.00000000,0.06149694,-0.99810727,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.443,0.100,6.000],[0.00000000,0.06149694,-0.99810727,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.443,0.100,15.000],[0.00000000,0.06149694,-0.99810727,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_215()
    MoveL [[243.147,18.696,6.000],[0.00000000,0.30901743,-0.95105637,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[243.147,18.696,5.000],[0.00000000,0.30901743,-0.95105637,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[243.147,18.696,0.000],[0.00000000,0.30901743,-0.95105637,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.196,14.728,-2.763],[0.00000000,0.30901743,-0.95105637,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[240.568,13.450,-3.653],[0.00000000,0.30382583,-0.95272759,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[239.912,12.186,-4.543],[0.00000000,0.29862519,-0.95437047,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[239.888,12.140,-4.576],[0.00000000,0.29862519,-0.95437047,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[239.575,11.538,-5.000],[0.00000000,0.29312250,-0.95607489,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[239.256,10.923,-5.000],[0.00000000,0.28749078,-0.95778340,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[238.568,9.736,-5.000],[0.00000000,0.27631739,-0.96106644,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[238.215,9.127,-5.000],[0.00000000,0.27631739,-0.96106644,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[237.880,8.549,-5.000],[0.00000000,0.26724779,-0.96362784,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[237.524,7.985,-5.000],[0.00000000,0.25815446,-0.96610366,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[237.518,7.975,-5.000],[0.00000000,0.25815446,-0.96610366,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[237.168,7.421,-5.000],[0.00000000,0.25173698,-0.96779569,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[236.803,6.876,-5.000],[0.00000000,0.24530841,-0.96944509,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[236.797,6.867,-5.000],[0.00000000,0.24530841,-0.96944509,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[236.439,6.331,-5.000],[0.00000000,0.23858632,-0.97112129,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[236.286,6.117,-5.000],[0.00000000,0.23583775,-0.97179244,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[236.066,5.806,-4.762],[0.00000000,0.23185278,-0.97275089,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[236.060,5.797,-4.755],[0.00000000,0.23185278,-0.97275089,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[235.693,5.281,-4.359],[0.00000000,0.22481642,-0.97440114,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[235.311,4.775,-3.963],[0.00000000,0.21776831,-0.97600049,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[235.305,4.767,-3.957],[0.00000000,0.21776831,-0.97600049,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[234.930,4.269,-3.567],[0.00000000,0.21040939,-0.97761336,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[234.540,3.783,-3.178],[0.00000000,0.20303852,-0.97917075,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[234.534,3.776,-3.172],[0.00000000,0.20303852,-0.97917075,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[234.149,3.297,-2.788],[0.00000000,0.19535052,-0.98073349,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[233.750,2.831,-2.404],[0.00000000,0.18765049,-0.98223587,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[233.745,2.824,-2.399],[0.00000000,0.18765049,-0.98223587,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[233.351,2.364,-2.021],[0.00000000,0.17962909,-0.98373441,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[232.943,1.918,-1.643],[0.00000000,0.17159574,-0.98516745,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[232.938,1.912,-1.638],[0.00000000,0.17159574,-0.98516745,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[232.535,1.471,-1.265],[0.00000000,0.16323935,-0.98658650,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[232.118,1.045,-0.892],[0.00000000,0.15487124,-0.98793466,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[231.992,0.916,-0.779],[0.00000000,0.15487124,-0.98793466,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[231.847,0.767,-0.649],[0.00000000,0.13974080,-0.99018812,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[231.701,0.619,-0.519],[0.00000000,0.12457767,-0.99220986,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[231.539,0.489,-0.390],[0.00000000,0.10938539,-0.99399941,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[231.377,0.359,-0.260],[0.00000000,0.09416751,-0.99555637,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[231.052,0.100,0.000],[0.00000000,0.09416751,-0.99555637,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[231.052,0.100,5.000],[0.00000000,0.09416751,-0.99555637,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[231.052,0.100,6.000],[0.00000000,0.09416751,-0.99555637,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[231.052,0.100,15.000],[0.00000000,0.09416751,-0.99555637,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_216()
    MoveL [[235.320,0.100,6.000],[0.00000000,0.44443721,-0.89581000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.320,0.100,5.000],[0.00000000,0.44443721,-0.89581000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.320,0.100,0.000],[0.00000000,0.44443721,-0.89581000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.480,8.098,-5.000],[0.00000000,0.44443721,-0.89581000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[235.484,8.315,-5.000],[0.00000000,0.44443721,-0.89581000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[235.604,14.314,-5.000],[0.00000000,0.44311477,-0.89646489,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.760,20.312,-5.000],[0.00000000,0.44179137,-0.89711782,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[235.806,22.096,-5.000],[0.00000000,0.44179137,-0.89711782,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[235.961,28.094,-5.000],[0.00000000,0.44030176,-0.89784985,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.157,34.090,-5.000],[0.00000000,0.43881094,-0.89857941,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.246,36.839,-5.000],[0.00000000,0.43881094,-0.89857941,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.389,41.216,-5.000],[0.00000000,0.43800840,-0.89897088,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[236.416,41.975,-5.000],[0.00000000,0.43786928,-0.89903865,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[236.547,45.593,-2.737],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.705,49.969,0.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[236.705,49.969,5.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.705,49.969,6.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.705,49.969,15.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_217()
    MoveL [[228.150,0.100,6.000],[0.00000000,0.44443784,-0.89580969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.150,0.100,5.000],[0.00000000,0.44443784,-0.89580969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.150,0.100,0.000],[0.00000000,0.44443784,-0.89580969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.310,8.098,-5.000],[0.00000000,0.44443784,-0.89580969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[228.318,8.479,-5.000],[0.00000000,0.44443784,-0.89580969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[228.438,14.478,-5.000],[0.00000000,0.44311503,-0.89646476,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.593,20.476,-5.000],[0.00000000,0.44179126,-0.89711787,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[228.641,22.305,-5.000],[0.00000000,0.44179126,-0.89711787,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[228.796,28.303,-5.000],[0.00000000,0.44030163,-0.89784992,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.991,34.299,-5.000],[0.00000000,0.43881079,-0.89857949,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[229.041,35.819,-5.000],[0.00000000,0.43881079,-0.89857949,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[229.225,41.475,-5.000],[0.00000000,0.43800833,-0.89897091,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.345,44.791,-5.000],[0.00000000,0.43753764,-0.89920010,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.429,47.130,-3.537],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.634,52.786,0.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[229.634,52.786,5.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.634,52.786,6.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.634,52.786,15.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_218()
    MoveL [[220.981,0.100,6.000],[0.00000000,0.41119718,-0.91154642,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[220.981,0.100,5.000],[0.00000000,0.41119718,-0.91154642,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[220.981,0.100,0.000],[0.00000000,0.41119718,-0.91154642,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[220.982,0.111,-0.007],[0.00000000,0.41119718,-0.91154642,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[220.983,0.122,-0.014],[0.00000000,0.42792104,-0.90381612,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[220.983,0.133,-0.021],[0.00000000,0.44449964,-0.89577903,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[221.141,8.098,-5.000],[0.00000000,0.44449964,-0.89577903,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[221.152,8.642,-5.000],[0.00000000,0.44449964,-0.89577903,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[221.271,14.641,-5.000],[0.00000000,0.44314590,-0.89644950,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.427,20.639,-5.000],[0.00000000,0.44179115,-0.89711793,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[221.475,22.514,-5.000],[0.00000000,0.44179115,-0.89711793,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[221.631,28.511,-5.000],[0.00000000,0.44030150,-0.89784998,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.826,34.508,-5.000],[0.00000000,0.43881064,-0.89857956,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.919,37.357,-5.000],[0.00000000,0.43881064,-0.89857956,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.061,41.734,-5.000],[0.00000000,0.43800825,-0.89897095,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[222.089,42.492,-5.000],[0.00000000,0.43786916,-0.89903871,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[222.220,46.111,-2.737],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.378,50.487,0.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[222.378,50.487,5.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.378,50.487,6.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.378,50.487,15.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_219()
    MoveL [[227.790,45.257,6.000],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.790,45.257,5.000],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.790,45.257,0.000],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[227.603,42.732,-1.583],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.416,40.206,-3.166],[0.00000000,0.59118174,-0.80653837,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.075,37.696,-4.749],[0.00000000,0.57063700,-0.82120242,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[227.021,37.298,-5.000],[0.00000000,0.56933283,-0.82210713,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[226.802,35.687,-5.000],[0.00000000,0.56403718,-0.82574939,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[226.283,31.862,-5.000],[0.00000000,0.54958441,-0.83543819,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.732,28.041,-5.000],[0.00000000,0.53366297,-0.84569725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[225.682,27.694,-5.000],[0.00000000,0.53235866,-0.84651890,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[225.181,24.220,-5.000],[0.00000000,0.51704365,-0.85595903,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.646,20.751,-5.000],[0.00000000,0.50004874,-0.86599726,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[224.593,20.403,-5.000],[0.00000000,0.49854055,-0.86686638,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[224.111,17.282,-5.000],[0.00000000,0.48216975,-0.87607781,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.592,14.166,-5.000],[0.00000000,0.46385084,-0.88591331,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[223.534,13.818,-5.000],[0.00000000,0.46207706,-0.88683978,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[223.073,11.050,-5.000],[0.00000000,0.44437505,-0.89584084,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.570,8.289,-5.000],[0.00000000,0.42437489,-0.90548658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[222.509,7.958,-5.000],[0.00000000,0.42235137,-0.90643219,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[222.506,7.940,-4.989],[0.00000000,0.42224255,-0.90648289,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[222.066,5.528,-3.456],[0.00000000,0.40279548,-0.91529001,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.580,3.125,-1.924],[0.00000000,0.38057705,-0.92474921,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.155,1.029,-0.587],[0.00000000,0.36460184,-0.93116352,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[221.093,0.722,-0.391],[0.00000000,0.38144381,-0.92439203,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[221.057,0.411,-0.196],[0.00000000,0.40050325,-0.91629534,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[221.020,0.100,0.000],[0.00000000,0.40050325,-0.91629534,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.020,0.100,5.000],[0.00000000,0.40050325,-0.91629534,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.020,0.100,6.000],[0.00000000,0.40050325,-0.91629534,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.020,0.100,15.000],[0.00000000,0.40050325,-0.91629534,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_220()
    MoveL [[232.033,46.427,6.000],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.033,46.427,5.000],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.033,46.427,0.000],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[231.792,43.164,-2.045],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.550,39.900,-4.091],[0.00000000,0.60318608,-0.79760049,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[231.441,38.449,-5.000],[0.00000000,0.59850171,-0.80112153,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[231.304,36.637,-5.000],[0.00000000,0.59260348,-0.80549433,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[231.208,35.355,-5.000],[0.00000000,0.58850105,-0.80849645,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[230.919,31.507,-5.000],[0.00000000,0.57545327,-0.81783466,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.618,27.659,-5.000],[0.00000000,0.56098587,-0.82782537,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[230.591,27.311,-5.000],[0.00000000,0.55971491,-0.82868523,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[230.318,23.811,-5.000],[0.00000000,0.54607890,-0.83773375,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.033,20.311,-5.000],[0.00000000,0.53082245,-0.84748305,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[230.005,19.964,-5.000],[0.00000000,0.52935718,-0.84839907,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[229.748,16.812,-5.000],[0.00000000,0.51503291,-0.85717041,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.479,13.661,-5.000],[0.00000000,0.49883497,-0.86669699,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[229.449,13.314,-5.000],[0.00000000,0.49711980,-0.86768191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[229.210,10.511,-5.000],[0.00000000,0.48197391,-0.87618557,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.988,8.063,-5.000],[0.00000000,0.46685278,-0.88433505,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[228.956,7.709,-4.777],[0.00000000,0.46462730,-0.88550634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[228.920,7.312,-4.528],[0.00000000,0.46228891,-0.88672936,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[228.702,4.907,-3.019],[0.00000000,0.44598051,-0.89504267,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.463,2.503,-1.509],[0.00000000,0.42673446,-0.90437697,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.225,0.100,0.000],[0.00000000,0.40877195,-0.91263656,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.225,0.100,5.000],[0.00000000,0.40877195,-0.91263656,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.225,0.100,6.000],[0.00000000,0.40877195,-0.91263656,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.225,0.100,15.000],[0.00000000,0.40877195,-0.91263656,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_221()
    MoveL [[236.058,44.645,6.000],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.058,44.645,5.000],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.058,44.645,0.000],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.871,42.120,-1.583],[0.00000000,0.60343039,-0.79741568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.684,39.594,-3.166],[0.00000000,0.61502384,-0.78850851,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.645,37.062,-4.749],[0.00000000,0.61870546,-0.78562303,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[235.639,36.660,-5.000],[0.00000000,0.61746105,-0.78660146,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[235.614,35.027,-5.000],[0.00000000,0.61238254,-0.79056159,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[235.554,31.152,-5.000],[0.00000000,0.60067653,-0.79949216,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.504,27.277,-5.000],[0.00000000,0.58760905,-0.80914499,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[235.500,26.931,-5.000],[0.00000000,0.58638344,-0.81003362,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[235.455,23.401,-5.000],[0.00000000,0.57433806,-0.81861822,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.420,19.872,-5.000],[0.00000000,0.56074388,-0.82798931,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[235.417,19.527,-5.000],[0.00000000,0.55933812,-0.82893960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[235.386,16.342,-5.000],[0.00000000,0.54693027,-0.83717817,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.366,13.157,-5.000],[0.00000000,0.53273992,-0.84627902,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[235.364,12.814,-5.000],[0.00000000,0.53110701,-0.84730475,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[235.347,9.971,-5.000],[0.00000000,0.51831276,-0.85519114,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[235.344,8.100,-5.000],[0.00000000,0.50857654,-0.86101678,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[235.342,7.128,-4.393],[0.00000000,0.50343883,-0.86403087,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[235.341,6.377,-3.923],[0.00000000,0.49917596,-0.86650064,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[235.337,4.285,-2.616],[0.00000000,0.48832710,-0.87266067,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.346,2.192,-1.308],[0.00000000,0.47514598,-0.87990698,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.354,0.100,0.000],[0.00000000,0.46027970,-0.88777396,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.354,0.100,5.000],[0.00000000,0.46027970,-0.88777396,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.354,0.100,6.000],[0.00000000,0.46027970,-0.88777396,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.354,0.100,15.000],[0.00000000,0.46027970,-0.88777396,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_222()
    MoveL [[246.144,0.100,6.000],[0.00000000,0.44676977,-0.89464897,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.144,0.100,5.000],[0.00000000,0.44676977,-0.89464897,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.144,0.100,0.000],[0.00000000,0.44676977,-0.89464897,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[246.262,8.099,-5.000],[0.00000000,0.44676977,-0.89464897,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.503,24.334,-5.000],[0.00000000,0.44676977,-0.89464897,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.591,30.334,-5.000],[0.00000000,0.44773378,-0.89416691,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.654,36.333,-5.000],[0.00000000,0.44869726,-0.89368382,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.872,57.085,-5.000],[0.00000000,0.44869726,-0.89368382,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.918,61.465,-5.000],[0.00000000,0.44915803,-0.89345233,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[246.924,62.224,-5.000],[0.00000000,0.44923787,-0.89341219,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[246.955,65.844,-2.737],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.992,70.223,0.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[246.992,70.223,5.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.992,70.223,6.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.992,70.223,15.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_223()
    MoveL [[238.975,0.100,6.000],[0.00000000,0.44676984,-0.89464893,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.975,0.100,5.000],[0.00000000,0.44676984,-0.89464893,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.975,0.100,0.000],[0.00000000,0.44676984,-0.89464893,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[239.093,8.099,-5.000],[0.00000000,0.44676984,-0.89464893,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.335,24.425,-5.000],[0.00000000,0.44676984,-0.89464893,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.424,30.424,-5.000],[0.00000000,0.44773382,-0.89416689,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.487,36.424,-5.000],[0.00000000,0.44869727,-0.89368381,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.691,55.866,-5.000],[0.00000000,0.44869727,-0.89368381,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.750,61.525,-5.000],[0.00000000,0.44915804,-0.89345233,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.778,64.843,-5.000],[0.00000000,0.44942815,-0.89331648,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.798,67.184,-3.537],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.845,72.843,0.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[239.845,72.843,5.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.845,72.843,6.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.845,72.843,15.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_224()
    MoveL [[231.806,0.100,6.000],[0.00000000,0.41033954,-0.91193281,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[231.806,0.100,5.000],[0.00000000,0.41033954,-0.91193281,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[231.806,0.100,0.000],[0.00000000,0.41033954,-0.91193281,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[231.807,0.111,-0.007],[0.00000000,0.41033954,-0.91193281,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[231.808,0.122,-0.014],[0.00000000,0.42865281,-0.90346930,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[231.808,0.132,-0.020],[0.00000000,0.44679161,-0.89463806,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[231.925,8.099,-5.000],[0.00000000,0.44679161,-0.89463806,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.168,24.515,-5.000],[0.00000000,0.44679161,-0.89463806,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.256,30.514,-5.000],[0.00000000,0.44774470,-0.89416144,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.319,36.514,-5.000],[0.00000000,0.44869728,-0.89368381,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.536,57.206,-5.000],[0.00000000,0.44869728,-0.89368381,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.582,61.585,-5.000],[0.00000000,0.44915804,-0.89345232,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[232.588,62.344,-5.000],[0.00000000,0.44923788,-0.89341218,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[232.619,65.965,-2.737],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.656,70.344,0.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[232.656,70.344,5.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.656,70.344,6.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.656,70.344,15.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_225()
    MoveL [[249.900,61.310,6.000],[0.00000000,0.62865525,-0.77768411,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,61.310,5.000],[0.00000000,0.62865525,-0.77768411,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,61.310,0.000],[0.00000000,0.62865525,-0.77768411,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.628,61.921,-0.418],[0.00000000,0.62865525,-0.77768411,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[249.356,62.533,-0.837],[0.00000000,0.63861986,-0.76952237,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[249.053,63.130,-1.255],[0.00000000,0.64847852,-0.76123296,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[246.339,68.472,-5.000],[0.00000000,0.64847852,-0.76123296,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[245.599,69.928,-5.000],[0.00000000,0.64847852,-0.76123296,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[242.881,75.277,-5.000],[0.00000000,0.64543336,-0.76381659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.249,80.669,-5.000],[0.00000000,0.64237790,-0.76638804,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[239.527,82.148,-5.000],[0.00000000,0.64237790,-0.76638804,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[236.895,87.540,-5.000],[0.00000000,0.63901426,-0.76919488,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.358,92.977,-5.000],[0.00000000,0.63563836,-0.77198696,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.251,95.351,-5.000],[0.00000000,0.63563836,-0.77198696,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.399,99.320,-5.000],[0.00000000,0.63381971,-0.77348082,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[231.085,100.010,-5.000],[0.00000000,0.63350417,-0.77373927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[229.585,103.306,-2.737],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.770,107.292,0.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[227.770,107.292,5.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.770,107.292,6.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.770,107.292,15.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_226()
    MoveL [[249.900,45.925,6.000],[0.00000000,0.65178916,-0.75840022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,45.925,5.000],[0.00000000,0.65178916,-0.75840022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,45.925,0.000],[0.00000000,0.65178916,-0.75840022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[246.214,53.025,-5.000],[0.00000000,0.65178916,-0.75840022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[245.754,53.913,-5.000],[0.00000000,0.65178916,-0.75840022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[242.989,59.238,-5.000],[0.00000000,0.65013513,-0.75981860,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.272,64.588,-5.000],[0.00000000,0.64847802,-0.76123338,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.183,66.731,-5.000],[0.00000000,0.64847802,-0.76123338,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.465,72.080,-5.000],[0.00000000,0.64543278,-0.76381707,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.833,77.472,-5.000],[0.00000000,0.64237725,-0.76638859,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[233.059,79.059,-5.000],[0.00000000,0.64237725,-0.76638859,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[230.427,84.451,-5.000],[0.00000000,0.63901351,-0.76919551,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.890,89.888,-5.000],[0.00000000,0.63563750,-0.77198768,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[227.268,91.222,-5.000],[0.00000000,0.63563750,-0.77198768,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[224.875,96.350,-5.000],[0.00000000,0.63381928,-0.77348117,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.500,99.370,-5.000],[0.00000000,0.63275152,-0.77435490,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.531,101.501,-3.537],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.186,106.651,0.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[220.186,106.651,5.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[220.186,106.651,6.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[220.186,106.651,15.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_227()
    MoveL [[247.814,34.820,6.000],[0.00000000,0.65660968,-0.75423056,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.814,34.820,5.000],[0.00000000,0.65660968,-0.75423056,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.814,34.820,0.000],[0.00000000,0.65660968,-0.75423056,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[245.747,38.681,-2.737],[0.00000000,0.65660968,-0.75423056,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.039,41.873,-5.000],[0.00000000,0.65554132,-0.75515931,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[243.680,42.542,-5.000],[0.00000000,0.65531719,-0.75535381,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[241.640,46.417,-5.000],[0.00000000,0.65402278,-0.75647485,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.419,50.635,-5.000],[0.00000000,0.65402278,-0.75647485,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.623,55.944,-5.000],[0.00000000,0.65125450,-0.75885939,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.905,61.293,-5.000],[0.00000000,0.64847753,-0.76123379,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.767,63.534,-5.000],[0.00000000,0.64847753,-0.76123379,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.049,68.884,-5.000],[0.00000000,0.64543222,-0.76381755,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.417,74.276,-5.000],[0.00000000,0.64237661,-0.76638913,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[226.590,75.970,-5.000],[0.00000000,0.64237661,-0.76638913,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[223.959,81.362,-5.000],[0.00000000,0.63901276,-0.76919613,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.422,86.799,-5.000],[0.00000000,0.63563665,-0.77198838,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.203,89.412,-5.000],[0.00000000,0.63563665,-0.77198838,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.351,93.380,-5.000],[0.00000000,0.63381885,-0.77348152,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[218.036,94.071,-5.000],[0.00000000,0.63350346,-0.77373985,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[216.536,97.366,-2.737],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.722,101.352,0.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.722,101.352,5.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.722,101.352,6.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.722,101.352,15.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_228()
    MoveL [[198.221,113.768,6.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.221,113.768,5.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.221,113.768,0.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.796,114.561,-4.140],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[206.163,114.726,-5.000],[0.00000000,0.96719713,-0.25402700,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.917,114.817,-5.000],[0.00000000,0.96691397,-0.25510268,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[209.040,115.046,-5.000],[0.00000000,0.96611076,-0.25812786,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.163,115.275,-5.000],[0.00000000,0.96480660,-0.26296049,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.291,115.462,-5.000],[0.00000000,0.96347827,-0.26778654,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[213.591,115.488,-5.000],[0.00000000,0.96347827,-0.26778654,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[216.019,115.701,-5.000],[0.00000000,0.96245220,-0.27145122,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.449,115.877,-5.000],[0.00000000,0.96141219,-0.27511198,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[218.757,115.899,-5.000],[0.00000000,0.96141219,-0.27511198,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[221.496,116.098,-5.000],[0.00000000,0.96058526,-0.27798553,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.237,116.263,-5.000],[0.00000000,0.95974974,-0.28085660,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[224.551,116.282,-5.000],[0.00000000,0.95974974,-0.28085660,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[227.605,116.467,-5.000],[0.00000000,0.95906981,-0.28316972,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.661,116.622,-5.000],[0.00000000,0.95838431,-0.28548119,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[230.978,116.638,-5.000],[0.00000000,0.95838431,-0.28548119,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[234.350,116.809,-5.000],[0.00000000,0.95781576,-0.28738296,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.724,116.953,-5.000],[0.00000000,0.95724344,-0.28928359,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[238.043,116.967,-5.000],[0.00000000,0.95724344,-0.28928359,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[241.735,117.124,-5.000],[0.00000000,0.95676119,-0.29087459,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[241.905,117.131,-5.000],[0.00000000,0.95673890,-0.29094790,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[245.429,117.258,-2.797],[0.00000000,0.95627629,-0.29246478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.694,117.412,-0.129],[0.00000000,0.95627629,-0.29246478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[249.762,117.414,-0.086],[0.00000000,0.95780689,-0.28741254,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[249.831,117.418,-0.043],[0.00000000,0.95931079,-0.28235228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.422,0.000],[0.00000000,0.95931079,-0.28235228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.422,5.000],[0.00000000,0.95931079,-0.28235228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.422,6.000],[0.00000000,0.95931079,-0.28235228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.422,15.000],[0.00000000,0.95931079,-0.28235228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_229()
    MoveL [[196.538,106.345,6.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.538,106.345,5.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.538,106.345,0.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.481,107.303,-5.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[205.738,107.454,-5.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[207.775,107.700,-5.000],[0.00000000,0.96691169,-0.25511131,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.815,107.920,-5.000],[0.00000000,0.96610616,-0.25814510,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.856,108.140,-5.000],[0.00000000,0.96480327,-0.26297274,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.900,108.320,-5.000],[0.00000000,0.96347625,-0.26779380,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[214.221,108.348,-5.000],[0.00000000,0.96347625,-0.26779380,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[216.587,108.555,-5.000],[0.00000000,0.96245070,-0.27145655,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.956,108.727,-5.000],[0.00000000,0.96141122,-0.27511537,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[219.278,108.750,-5.000],[0.00000000,0.96141122,-0.27511537,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[221.969,108.945,-5.000],[0.00000000,0.96058452,-0.27798809,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.662,109.108,-5.000],[0.00000000,0.95974924,-0.28085833,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[224.985,109.127,-5.000],[0.00000000,0.95974924,-0.28085833,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[228.001,109.309,-5.000],[0.00000000,0.95906942,-0.28317105,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.019,109.462,-5.000],[0.00000000,0.95838403,-0.28548213,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[231.342,109.479,-5.000],[0.00000000,0.95838403,-0.28548213,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[234.684,109.648,-5.000],[0.00000000,0.95781554,-0.28738370,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.026,109.791,-5.000],[0.00000000,0.95724328,-0.28928413,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[238.350,109.805,-5.000],[0.00000000,0.95724328,-0.28928413,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[241.905,109.957,-5.000],[0.00000000,0.95680796,-0.29072071,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[242.017,109.962,-4.930],[0.00000000,0.95679431,-0.29076563,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[245.684,110.096,-2.637],[0.00000000,0.95634305,-0.29224643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,110.250,0.000],[0.00000000,0.95634305,-0.29224643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,110.250,5.000],[0.00000000,0.95634305,-0.29224643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,110.250,6.000],[0.00000000,0.95634305,-0.29224643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,110.250,15.000],[0.00000000,0.95634305,-0.29224643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_230()
    MoveL [[199.938,99.534,6.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.938,99.534,5.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.938,99.534,0.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.679,100.348,-4.244],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[207.880,100.492,-5.000],[0.00000000,0.96721818,-0.25394684,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[208.633,100.583,-5.000],[0.00000000,0.96690922,-0.25512067,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[210.591,100.794,-5.000],[0.00000000,0.96610116,-0.25816379,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[212.548,101.006,-5.000],[0.00000000,0.96479968,-0.26298590,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[214.510,101.178,-5.000],[0.00000000,0.96347412,-0.26780145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[214.852,101.208,-5.000],[0.00000000,0.96347412,-0.26780145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[217.156,101.410,-5.000],[0.00000000,0.96244912,-0.27146213,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.462,101.577,-5.000],[0.00000000,0.96141021,-0.27511889,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[219.798,101.601,-5.000],[0.00000000,0.96141021,-0.27511889,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[222.441,101.792,-5.000],[0.00000000,0.96058375,-0.27799074,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.086,101.952,-5.000],[0.00000000,0.95974872,-0.28086010,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[225.419,101.972,-5.000],[0.00000000,0.95974872,-0.28086010,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[228.397,102.152,-5.000],[0.00000000,0.95906902,-0.28317242,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.376,102.303,-5.000],[0.00000000,0.95838375,-0.28548309,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[231.707,102.320,-5.000],[0.00000000,0.95838375,-0.28548309,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[235.017,102.488,-5.000],[0.00000000,0.95781532,-0.28738445,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.328,102.629,-5.000],[0.00000000,0.95724311,-0.28928468,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[238.657,102.643,-5.000],[0.00000000,0.95724311,-0.28928468,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[241.905,102.782,-5.000],[0.00000000,0.95684379,-0.29060276,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[242.298,102.799,-4.754],[0.00000000,0.95679541,-0.29076202,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[245.939,102.932,-2.477],[0.00000000,0.95634542,-0.29223866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,103.077,0.000],[0.00000000,0.95634542,-0.29223866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,103.077,5.000],[0.00000000,0.95634542,-0.29223866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,103.077,6.000],[0.00000000,0.95634542,-0.29223866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,103.077,15.000],[0.00000000,0.95634542,-0.29223866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_231()
    MoveL [[249.900,100.477,6.000],[0.00000000,0.88501105,-0.46557002,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,100.477,5.000],[0.00000000,0.88501105,-0.46557002,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,100.477,0.000],[0.00000000,0.88501105,-0.46557002,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[244.833,100.278,-3.169],[0.00000000,0.88501105,-0.46557002,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.906,100.163,-5.000],[0.00000000,0.88546840,-0.46469959,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.889,100.084,-5.000],[0.00000000,0.88578311,-0.46409943,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.947,99.857,-5.000],[0.00000000,0.88655273,-0.46262756,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[234.584,99.840,-5.000],[0.00000000,0.88655273,-0.46262756,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[230.005,99.630,-5.000],[0.00000000,0.88748834,-0.46083018,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.427,99.382,-5.000],[0.00000000,0.88842030,-0.45903090,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[225.063,99.363,-5.000],[0.00000000,0.88842030,-0.45903090,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[220.849,99.135,-5.000],[0.00000000,0.88950155,-0.45693215,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.638,98.867,-5.000],[0.00000000,0.89057784,-0.45483086,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[216.271,98.844,-5.000],[0.00000000,0.89057784,-0.45483086,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[212.427,98.600,-5.000],[0.00000000,0.89184118,-0.45234866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.585,98.313,-5.000],[0.00000000,0.89309760,-0.44986296,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[208.215,98.285,-5.000],[0.00000000,0.89309760,-0.44986296,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[204.743,98.025,-5.000],[0.00000000,0.89459253,-0.44688276,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.275,97.720,-5.000],[0.00000000,0.89607752,-0.44389761,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[200.900,97.687,-5.000],[0.00000000,0.89607752,-0.44389761,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[197.807,97.414,-5.000],[0.00000000,0.89787285,-0.44025487,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.718,97.091,-5.000],[0.00000000,0.89965337,-0.43660487,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[194.336,97.051,-5.000],[0.00000000,0.89965337,-0.43660487,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[191.629,96.768,-5.000],[0.00000000,0.90184725,-0.43205502,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.929,96.430,-5.000],[0.00000000,0.90401811,-0.42749415,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.228,96.093,-5.000],[0.00000000,0.90530932,-0.42475291,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.532,95.723,-5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.990,95.373,-5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.064,94.285,0.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.064,94.285,5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.064,94.285,6.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.064,94.285,15.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_232()
    MoveL [[249.900,109.809,6.000],[0.00000000,0.88500778,-0.46557624,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,109.809,5.000],[0.00000000,0.88500778,-0.46557624,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,109.809,0.000],[0.00000000,0.88500778,-0.46557624,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[244.474,109.596,-3.394],[0.00000000,0.88500778,-0.46557624,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.906,109.495,-5.000],[0.00000000,0.88540716,-0.46481627,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.495,109.400,-5.000],[0.00000000,0.88578159,-0.46410233,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.518,109.172,-5.000],[0.00000000,0.88655295,-0.46262714,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[234.161,109.155,-5.000],[0.00000000,0.88655295,-0.46262714,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[229.540,108.943,-5.000],[0.00000000,0.88748862,-0.46082964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.922,108.693,-5.000],[0.00000000,0.88842064,-0.45903024,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[224.565,108.674,-5.000],[0.00000000,0.88842064,-0.45903024,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[220.303,108.444,-5.000],[0.00000000,0.88950199,-0.45693129,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.045,108.173,-5.000],[0.00000000,0.89057839,-0.45482979,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[215.687,108.150,-5.000],[0.00000000,0.89057839,-0.45482979,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[211.786,107.903,-5.000],[0.00000000,0.89184191,-0.45234722,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.887,107.611,-5.000],[0.00000000,0.89309851,-0.44986115,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[207.529,107.584,-5.000],[0.00000000,0.89309851,-0.44986115,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[203.989,107.320,-5.000],[0.00000000,0.89459378,-0.44688025,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.453,107.008,-5.000],[0.00000000,0.89607911,-0.44389439,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[200.094,106.976,-5.000],[0.00000000,0.89607911,-0.44389439,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[196.916,106.696,-5.000],[0.00000000,0.89787513,-0.44025022,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.743,106.364,-5.000],[0.00000000,0.89965632,-0.43659878,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[193.383,106.327,-5.000],[0.00000000,0.89965632,-0.43659878,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[190.571,106.033,-5.000],[0.00000000,0.90185168,-0.43204576,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.765,105.682,-5.000],[0.00000000,0.90402400,-0.42748170,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.959,105.331,-5.000],[0.00000000,0.90531225,-0.42474667,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.158,104.946,-5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.338,103.872,-5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.413,102.783,0.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[166.413,102.783,5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.413,102.783,6.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.413,102.783,15.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_233()
    MoveL [[249.900,119.140,6.000],[0.00000000,0.89637121,-0.44330424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,119.140,5.000],[0.00000000,0.89637121,-0.44330424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,119.140,0.000],[0.00000000,0.89637121,-0.44330424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.867,119.137,-0.021],[0.00000000,0.89637121,-0.44330424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[249.834,119.134,-0.042],[0.00000000,0.89071677,-0.45455873,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[249.800,119.133,-0.063],[0.00000000,0.88492102,-0.46574111,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[244.115,118.912,-3.619],[0.00000000,0.88492102,-0.46574111,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.906,118.826,-5.000],[0.00000000,0.88528145,-0.46505564,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.101,118.717,-5.000],[0.00000000,0.88573846,-0.46418464,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.089,118.487,-5.000],[0.00000000,0.88655317,-0.46262672,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[233.737,118.471,-5.000],[0.00000000,0.88655317,-0.46262672,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[229.076,118.256,-5.000],[0.00000000,0.88748889,-0.46082910,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.417,118.005,-5.000],[0.00000000,0.88842098,-0.45902959,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[224.067,117.986,-5.000],[0.00000000,0.88842098,-0.45902959,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[219.758,117.753,-5.000],[0.00000000,0.88950243,-0.45693044,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.451,117.479,-5.000],[0.00000000,0.89057892,-0.45482874,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[215.103,117.457,-5.000],[0.00000000,0.89057892,-0.45482874,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[211.145,117.205,-5.000],[0.00000000,0.89184262,-0.45234582,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.190,116.910,-5.000],[0.00000000,0.89309940,-0.44985939,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[206.843,116.884,-5.000],[0.00000000,0.89309940,-0.44985939,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[203.235,116.614,-5.000],[0.00000000,0.89459500,-0.44687783,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.630,116.296,-5.000],[0.00000000,0.89608064,-0.44389129,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[199.287,116.266,-5.000],[0.00000000,0.89608064,-0.44389129,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[196.025,115.978,-5.000],[0.00000000,0.89787730,-0.44024579,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.769,115.638,-5.000],[0.00000000,0.89965913,-0.43659301,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[192.431,115.602,-5.000],[0.00000000,0.89965913,-0.43659301,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[189.513,115.297,-5.000],[0.00000000,0.90185583,-0.43203711,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.602,114.933,-5.000],[0.00000000,0.90402946,-0.42747015,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.691,114.569,-5.000],[0.00000000,0.90531496,-0.42474089,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.784,114.170,-5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.069,113.110,-5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.144,112.022,0.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.144,112.022,5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.144,112.022,6.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.144,112.022,15.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_234()
    MoveL [[249.900,128.471,6.000],[0.00000000,0.88625716,-0.46319354,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,128.471,5.000],[0.00000000,0.88625716,-0.46319354,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,128.471,0.000],[0.00000000,0.88625716,-0.46319354,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.700,128.462,-0.125],[0.00000000,0.88625716,-0.46319354,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[249.501,128.453,-0.250],[0.00000000,0.88559008,-0.46446767,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[249.301,128.446,-0.375],[0.00000000,0.88492116,-0.46574084,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[243.756,128.230,-3.843],[0.00000000,0.88492116,-0.46574084,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.906,128.158,-5.000],[0.00000000,0.88522099,-0.46517071,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.707,128.034,-5.000],[0.00000000,0.88573864,-0.46418429,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.659,127.802,-5.000],[0.00000000,0.88655338,-0.46262631,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[233.314,127.786,-5.000],[0.00000000,0.88655338,-0.46262631,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[228.612,127.570,-5.000],[0.00000000,0.88748917,-0.46082858,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.912,127.316,-5.000],[0.00000000,0.88842131,-0.45902895,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[223.569,127.297,-5.000],[0.00000000,0.88842131,-0.45902895,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[219.212,127.062,-5.000],[0.00000000,0.88950286,-0.45692961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.858,126.785,-5.000],[0.00000000,0.89057944,-0.45482772,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[214.518,126.763,-5.000],[0.00000000,0.89057944,-0.45482772,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[210.504,126.508,-5.000],[0.00000000,0.89184331,-0.45234446,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.492,126.208,-5.000],[0.00000000,0.89310026,-0.44985768,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[206.158,126.183,-5.000],[0.00000000,0.89310026,-0.44985768,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[202.481,125.908,-5.000],[0.00000000,0.89459617,-0.44687548,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.808,125.585,-5.000],[0.00000000,0.89608212,-0.44388831,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[198.480,125.556,-5.000],[0.00000000,0.89608212,-0.44388831,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[195.135,125.261,-5.000],[0.00000000,0.89787937,-0.44024156,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.795,124.911,-5.000],[0.00000000,0.89966179,-0.43658753,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.478,124.878,-5.000],[0.00000000,0.89966179,-0.43658753,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[188.454,124.562,-5.000],[0.00000000,0.90185971,-0.43202900,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.438,124.185,-5.000],[0.00000000,0.90403454,-0.42745941,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.422,123.807,-5.000],[0.00000000,0.90531748,-0.42473551,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.410,123.393,-5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.183,123.088,-5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.257,121.999,0.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[169.257,121.999,5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.257,121.999,6.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.257,121.999,15.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_235()
    MoveL [[0.100,211.794,6.000],[0.00000000,0.63990816,-0.76845140,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,211.794,5.000],[0.00000000,0.63990816,-0.76845140,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,211.794,0.000],[0.00000000,0.63990816,-0.76845140,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.580,206.630,-3.580],[0.00000000,0.63990816,-0.76845140,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.563,204.582,-5.000],[0.00000000,0.63692182,-0.77092840,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.059,201.467,-5.000],[0.00000000,0.63235967,-0.77467493,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.334,196.210,-5.000],[0.00000000,0.62475067,-0.78082431,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.510,193.493,-5.000],[0.00000000,0.62475067,-0.78082431,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.609,190.954,-5.000],[0.00000000,0.61731608,-0.78671523,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.611,188.375,-5.000],[0.00000000,0.60982596,-0.79253536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[10.634,188.317,-5.000],[0.00000000,0.60982596,-0.79253536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[11.613,185.796,-5.000],[0.00000000,0.60453458,-0.79657889,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.525,183.251,-5.000],[0.00000000,0.59921640,-0.80058710,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[12.546,183.194,-5.000],[0.00000000,0.59921640,-0.80058710,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[13.437,180.705,-5.000],[0.00000000,0.59364697,-0.80472559,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.259,178.192,-5.000],[0.00000000,0.58804896,-0.80882533,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[14.277,178.137,-5.000],[0.00000000,0.58804896,-0.80882533,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[15.081,175.680,-5.000],[0.00000000,0.58219031,-0.81305255,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.814,173.201,-5.000],[0.00000000,0.57630127,-0.81723733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.546,170.721,-5.000],[0.00000000,0.57325499,-0.81937703,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[16.750,169.990,-5.000],[0.00000000,0.57235911,-0.82000308,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.242,168.232,-3.859],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.903,162.285,0.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[18.903,162.285,5.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.903,162.285,6.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.903,162.285,15.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_236()
    MoveL [[0.100,226.825,6.000],[0.00000000,0.65669802,-0.75415364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.825,5.000],[0.00000000,0.65669802,-0.75415364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.825,0.000],[0.00000000,0.65669802,-0.75415364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.315,220.823,-4.255],[0.00000000,0.65669802,-0.75415364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[3.877,219.773,-5.000],[0.00000000,0.65533887,-0.75533500,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[6.148,215.534,-5.000],[0.00000000,0.64983087,-0.76007884,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.787,210.146,-5.000],[0.00000000,0.64291026,-0.76594151,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[8.970,209.773,-5.000],[0.00000000,0.64291026,-0.76594151,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[11.567,204.471,-5.000],[0.00000000,0.63387108,-0.77343872,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.912,199.054,-5.000],[0.00000000,0.62474447,-0.78082927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.121,196.261,-5.000],[0.00000000,0.62474447,-0.78082927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.257,193.636,-5.000],[0.00000000,0.61731206,-0.78671839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.293,190.970,-5.000],[0.00000000,0.60982414,-0.79253676,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[17.314,190.915,-5.000],[0.00000000,0.60982414,-0.79253676,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[18.329,188.304,-5.000],[0.00000000,0.60453267,-0.79658035,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.273,185.667,-5.000],[0.00000000,0.59921439,-0.80058861,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[19.292,185.613,-5.000],[0.00000000,0.59921439,-0.80058861,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[20.218,183.029,-5.000],[0.00000000,0.59364486,-0.80472715,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.072,180.420,-5.000],[0.00000000,0.58804674,-0.80882695,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[21.088,180.368,-5.000],[0.00000000,0.58804674,-0.80882695,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[21.925,177.811,-5.000],[0.00000000,0.58218798,-0.81305421,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.688,175.231,-5.000],[0.00000000,0.57629884,-0.81723904,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.450,172.650,-5.000],[0.00000000,0.57325377,-0.81937788,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.174,170.058,-5.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[24.343,169.454,-5.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[26.495,161.749,0.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[26.495,161.749,5.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.495,161.749,6.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.495,161.749,15.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_237()
    MoveL [[1.881,237.986,6.000],[0.00000000,0.66684974,-0.74519221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.881,237.986,5.000],[0.00000000,0.66684974,-0.74519221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.881,237.986,0.000],[0.00000000,0.66684974,-0.74519221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.053,234.183,-2.737],[0.00000000,0.66684974,-0.74519221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.848,231.039,-5.000],[0.00000000,0.66372734,-0.74797461,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[6.225,230.380,-5.000],[0.00000000,0.66307131,-0.74855624,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.319,226.533,-5.000],[0.00000000,0.65927590,-0.75190111,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.645,224.098,-5.000],[0.00000000,0.65927590,-0.75190111,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.514,218.828,-5.000],[0.00000000,0.65112860,-0.75896742,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.154,213.440,-5.000],[0.00000000,0.64290557,-0.76594545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[15.436,212.864,-5.000],[0.00000000,0.64290557,-0.76594545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[18.075,207.476,-5.000],[0.00000000,0.63386582,-0.77344303,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.459,201.969,-5.000],[0.00000000,0.62473864,-0.78083394,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.731,199.029,-5.000],[0.00000000,0.62473864,-0.78083394,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.905,196.318,-5.000],[0.00000000,0.61730827,-0.78672136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.974,193.565,-5.000],[0.00000000,0.60982243,-0.79253807,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[23.994,193.514,-5.000],[0.00000000,0.60982243,-0.79253807,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[25.044,190.812,-5.000],[0.00000000,0.60453088,-0.79658171,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.021,188.083,-5.000],[0.00000000,0.59921251,-0.80059001,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[26.039,188.033,-5.000],[0.00000000,0.59921251,-0.80059001,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[26.999,185.353,-5.000],[0.00000000,0.59364289,-0.80472860,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.884,182.648,-5.000],[0.00000000,0.58804468,-0.80882845,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[27.900,182.600,-5.000],[0.00000000,0.58804468,-0.80882845,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[28.769,179.942,-5.000],[0.00000000,0.58218583,-0.81305575,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.562,177.260,-5.000],[0.00000000,0.57629659,-0.81724063,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.354,174.579,-5.000],[0.00000000,0.57325265,-0.81937867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[30.558,173.848,-5.000],[0.00000000,0.57242512,-0.81995700,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[31.106,171.885,-3.727],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.710,166.143,0.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.710,166.143,5.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.710,166.143,6.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.710,166.143,15.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_238()
    MoveL [[20.074,158.430,6.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.074,158.430,5.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.074,158.430,0.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[21.362,154.245,-2.737],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.428,150.785,-5.000],[0.00000000,0.57885463,-0.81543076,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[22.651,150.059,-5.000],[0.00000000,0.57841693,-0.81574129,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[23.888,145.858,-5.000],[0.00000000,0.57588809,-0.81752854,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.100,141.740,-5.000],[0.00000000,0.57588809,-0.81752854,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.794,135.984,-5.000],[0.00000000,0.57105194,-0.82091393,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.352,130.190,-5.000],[0.00000000,0.56619589,-0.82427072,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.166,127.163,-5.000],[0.00000000,0.56619589,-0.82427072,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.724,121.369,-5.000],[0.00000000,0.56162111,-0.82739454,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.153,115.542,-5.000],[0.00000000,0.55702910,-0.83049297,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.011,112.042,-5.000],[0.00000000,0.55702910,-0.83049297,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.440,106.215,-5.000],[0.00000000,0.55270013,-0.83338020,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.748,100.359,-5.000],[0.00000000,0.54835620,-0.83624487,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.637,96.376,-5.000],[0.00000000,0.54835620,-0.83624487,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.945,90.520,-5.000],[0.00000000,0.54425797,-0.83891791,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.138,84.639,-5.000],[0.00000000,0.54014671,-0.84157087,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.368,78.576,-5.000],[0.00000000,0.54014671,-0.84157087,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.238,74.284,-5.000],[0.00000000,0.53817787,-0.84283129,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.382,73.539,-5.000],[0.00000000,0.53783637,-0.84304925,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[42.069,69.984,-2.737],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.899,65.684,0.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.899,65.684,5.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.899,65.684,6.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.899,65.684,15.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_239()
    MoveL [[12.470,158.767,6.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.470,158.767,5.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.470,158.767,0.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[14.135,153.359,-3.537],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.824,151.121,-5.000],[0.00000000,0.57989696,-0.81468982,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.800,147.950,-5.000],[0.00000000,0.57841645,-0.81574163,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.398,142.521,-5.000],[0.00000000,0.57588713,-0.81752921,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.200,139.798,-5.000],[0.00000000,0.57588713,-0.81752921,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.894,134.042,-5.000],[0.00000000,0.57105105,-0.82091455,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.452,128.248,-5.000],[0.00000000,0.56619507,-0.82427128,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.223,125.380,-5.000],[0.00000000,0.56619507,-0.82427128,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.781,119.586,-5.000],[0.00000000,0.56162036,-0.82739505,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.210,113.758,-5.000],[0.00000000,0.55702841,-0.83049344,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.032,110.408,-5.000],[0.00000000,0.55702841,-0.83049344,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.461,104.581,-5.000],[0.00000000,0.55269950,-0.83338062,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.768,98.725,-5.000],[0.00000000,0.54835562,-0.83624525,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.626,94.883,-5.000],[0.00000000,0.54835562,-0.83624525,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.934,89.027,-5.000],[0.00000000,0.54425743,-0.83891826,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.127,83.147,-5.000],[0.00000000,0.54014621,-0.84157119,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.075,78.471,-5.000],[0.00000000,0.54014621,-0.84157119,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.200,72.925,-5.000],[0.00000000,0.53817763,-0.84283144,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.829,69.667,-5.000],[0.00000000,0.53702196,-0.84356826,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.273,67.369,-3.537],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.346,61.812,0.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.346,61.812,5.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.346,61.812,6.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.346,61.812,15.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_240()
    MoveL [[6.372,154.212,6.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.372,154.212,5.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.372,154.212,0.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[7.660,150.026,-2.737],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.726,146.566,-5.000],[0.00000000,0.57885383,-0.81543132,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.949,145.841,-5.000],[0.00000000,0.57841596,-0.81574198,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[10.186,141.640,-5.000],[0.00000000,0.57588615,-0.81752990,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.299,137.856,-5.000],[0.00000000,0.57588615,-0.81752990,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.994,132.101,-5.000],[0.00000000,0.57105015,-0.82091518,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.552,126.306,-5.000],[0.00000000,0.56619424,-0.82427185,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.280,123.597,-5.000],[0.00000000,0.56619424,-0.82427185,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.838,117.803,-5.000],[0.00000000,0.56161959,-0.82739557,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.267,111.975,-5.000],[0.00000000,0.55702771,-0.83049391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.052,108.774,-5.000],[0.00000000,0.55702771,-0.83049391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.481,102.947,-5.000],[0.00000000,0.55269885,-0.83338105,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.789,97.091,-5.000],[0.00000000,0.54835502,-0.83624564,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.615,93.390,-5.000],[0.00000000,0.54835502,-0.83624564,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.923,87.535,-5.000],[0.00000000,0.54425688,-0.83891862,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.116,81.654,-5.000],[0.00000000,0.54014571,-0.84157152,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.291,75.858,-5.000],[0.00000000,0.54014571,-0.84157152,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.162,71.566,-5.000],[0.00000000,0.53817737,-0.84283161,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.306,70.821,-5.000],[0.00000000,0.53783595,-0.84304952,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.992,67.266,-2.737],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.823,62.966,0.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.823,62.966,5.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.823,62.966,6.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.823,62.966,15.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_241()
    MoveL [[24.260,104.299,6.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.260,104.299,5.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.260,104.299,0.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.581,99.860,-2.806],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.051,96.391,-5.000],[0.00000000,0.38648692,-0.92229489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[22.936,95.641,-5.000],[0.00000000,0.38692116,-0.92211280,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[22.335,91.415,-5.000],[0.00000000,0.38936180,-0.92108490,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.734,87.189,-5.000],[0.00000000,0.39369825,-0.91923973,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.213,82.952,-5.000],[0.00000000,0.39802595,-0.91737415,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[21.170,82.602,-5.000],[0.00000000,0.39802595,-0.91737415,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[20.606,78.015,-5.000],[0.00000000,0.40175567,-0.91574690,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.116,73.419,-5.000],[0.00000000,0.40547873,-0.91410448,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[20.079,73.069,-5.000],[0.00000000,0.40547873,-0.91410448,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[19.552,68.123,-5.000],[0.00000000,0.40871881,-0.91266036,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.096,63.170,-5.000],[0.00000000,0.41195376,-0.91120475,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[19.064,62.820,-5.000],[0.00000000,0.41195376,-0.91120475,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[18.575,57.516,-5.000],[0.00000000,0.41479342,-0.90991561,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.152,52.207,-5.000],[0.00000000,0.41762906,-0.90861761,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[18.021,50.563,-5.000],[0.00000000,0.41762906,-0.90861761,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[17.674,46.197,-5.000],[0.00000000,0.41892027,-0.90802302,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.618,45.440,-5.000],[0.00000000,0.41914395,-0.90791979,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.351,41.829,-2.737],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.028,37.462,0.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.028,37.462,5.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.028,37.462,6.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.028,37.462,15.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_242()
    MoveL [[17.562,107.913,6.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.562,107.913,5.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.562,107.913,0.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[16.507,101.017,-4.360],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[16.352,100.005,-5.000],[0.00000000,0.38505359,-0.92289422,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[15.850,96.725,-5.000],[0.00000000,0.38691958,-0.92211346,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.239,92.427,-5.000],[0.00000000,0.38935864,-0.92108623,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.628,88.128,-5.000],[0.00000000,0.39369567,-0.91924084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.098,83.819,-5.000],[0.00000000,0.39802396,-0.91737502,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[14.056,83.479,-5.000],[0.00000000,0.39802396,-0.91737502,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[13.484,78.830,-5.000],[0.00000000,0.40175402,-0.91574762,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.988,74.172,-5.000],[0.00000000,0.40547743,-0.91410506,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[12.952,73.830,-5.000],[0.00000000,0.40547743,-0.91410506,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[12.419,68.830,-5.000],[0.00000000,0.40871773,-0.91266085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.958,63.823,-5.000],[0.00000000,0.41195288,-0.91120515,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[11.926,63.479,-5.000],[0.00000000,0.41195288,-0.91120515,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[11.433,58.128,-5.000],[0.00000000,0.41479269,-0.90991594,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.006,52.772,-5.000],[0.00000000,0.41762846,-0.90861789,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[10.974,52.366,-5.000],[0.00000000,0.41762846,-0.90861789,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[10.525,46.725,-5.000],[0.00000000,0.41891997,-0.90802316,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.281,43.416,-5.000],[0.00000000,0.41967686,-0.90767358,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.108,41.081,-3.537],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.691,35.437,0.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.691,35.437,5.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.691,35.437,6.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.691,35.437,15.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_243()
    MoveL [[10.089,106.467,6.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[10.089,106.467,5.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[10.089,106.467,0.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.427,102.138,-2.737],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.879,98.559,-5.000],[0.00000000,0.38649534,-0.92229136,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.764,97.809,-5.000],[0.00000000,0.38691805,-0.92211410,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.148,93.473,-5.000],[0.00000000,0.38935559,-0.92108752,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[8.143,93.438,-5.000],[0.00000000,0.38935559,-0.92108752,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[7.521,89.068,-5.000],[0.00000000,0.39369318,-0.91924191,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.982,84.686,-5.000],[0.00000000,0.39802202,-0.91737586,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[6.942,84.356,-5.000],[0.00000000,0.39802202,-0.91737586,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[6.362,79.645,-5.000],[0.00000000,0.40175241,-0.91574833,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.860,74.925,-5.000],[0.00000000,0.40547615,-0.91410562,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[5.824,74.591,-5.000],[0.00000000,0.40547615,-0.91410562,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[5.286,69.537,-5.000],[0.00000000,0.40871666,-0.91266132,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.819,64.475,-5.000],[0.00000000,0.41195203,-0.91120553,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[4.788,64.138,-5.000],[0.00000000,0.41195203,-0.91120553,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[4.291,58.740,-5.000],[0.00000000,0.41479197,-0.90991627,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.860,53.336,-5.000],[0.00000000,0.41762787,-0.90861816,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[3.724,51.619,-5.000],[0.00000000,0.41762787,-0.90861816,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[3.376,47.253,-5.000],[0.00000000,0.41891967,-0.90802330,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[3.320,46.496,-5.000],[0.00000000,0.41914346,-0.90792002,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[3.054,42.886,-2.737],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.731,38.518,0.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.731,38.518,5.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.731,38.518,6.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.731,38.518,15.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_244()
    MoveL [[5.223,53.628,6.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.223,53.628,5.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.223,53.628,0.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[7.913,50.761,-2.457],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.223,49.365,-3.653],[0.00000000,0.79850183,-0.60199239,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.562,47.998,-4.850],[0.00000000,0.80171683,-0.59770404,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[10.731,47.826,-5.000],[0.00000000,0.80249557,-0.59665808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[11.902,46.630,-5.000],[0.00000000,0.80787763,-0.58935027,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[13.297,45.319,-5.000],[0.00000000,0.81395139,-0.58093299,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[13.331,45.288,-5.000],[0.00000000,0.81395139,-0.58093299,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[14.759,43.945,-5.000],[0.00000000,0.81967836,-0.57282404,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[16.240,42.660,-5.000],[0.00000000,0.82532456,-0.56465863,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[16.278,42.628,-5.000],[0.00000000,0.82532456,-0.56465863,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[17.796,41.311,-5.000],[0.00000000,0.83063740,-0.55681372,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.363,40.053,-5.000],[0.00000000,0.83587567,-0.54891882,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[19.404,40.020,-5.000],[0.00000000,0.83587567,-0.54891882,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[21.012,38.728,-5.000],[0.00000000,0.84079654,-0.54135125,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.665,37.496,-5.000],[0.00000000,0.84564891,-0.53373957,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[22.709,37.463,-5.000],[0.00000000,0.84564891,-0.53373957,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[24.407,36.197,-5.000],[0.00000000,0.85020147,-0.52645746,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.147,34.991,-5.000],[0.00000000,0.85469133,-0.51913652,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[26.195,34.958,-5.000],[0.00000000,0.85469133,-0.51913652,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[27.983,33.718,-5.000],[0.00000000,0.85889989,-0.51214352,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.810,32.538,-5.000],[0.00000000,0.86305123,-0.50511640,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[29.861,32.505,-5.000],[0.00000000,0.86305123,-0.50511640,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[31.739,31.292,-5.000],[0.00000000,0.86694006,-0.49841242,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.654,30.137,-5.000],[0.00000000,0.87077681,-0.49167850,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[33.707,30.105,-5.000],[0.00000000,0.87077681,-0.49167850,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[35.676,28.918,-5.000],[0.00000000,0.87436968,-0.48526041,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.678,27.790,-5.000],[0.00000000,0.87791524,-0.47881607,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[37.735,27.758,-5.000],[0.00000000,0.87791524,-0.47881607,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[39.793,26.598,-5.000],[0.00000000,0.88123503,-0.47267835,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.884,25.496,-5.000],[0.00000000,0.88451191,-0.46651762,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[41.942,25.465,-5.000],[0.00000000,0.88451191,-0.46651762,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[44.091,24.332,-5.000],[0.00000000,0.88904185,-0.45782593,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.283,23.284,-5.000],[0.00000000,0.89348639,-0.44909026,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.594,21.223,-5.000],[0.00000000,0.89348639,-0.44909026,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[51.286,20.892,-5.000],[0.00000000,0.89420621,-0.44765528,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.230,19.962,-3.653],[0.00000000,0.89621476,-0.44362045,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.897,18.767,-1.827],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.564,17.571,0.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.564,17.571,5.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.564,17.571,6.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.564,17.571,15.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_245()
    MoveL [[0.928,49.597,6.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.928,49.597,5.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.928,49.597,0.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.532,46.822,-2.379],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.927,45.335,-3.653],[0.00000000,0.79849970,-0.60199520,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.354,43.878,-4.928],[0.00000000,0.80171261,-0.59770970,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[6.435,43.795,-5.000],[0.00000000,0.80206412,-0.59723793,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[7.781,42.421,-5.000],[0.00000000,0.80787357,-0.58935583,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[9.267,41.024,-5.000],[0.00000000,0.81394749,-0.58093845,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[9.297,40.996,-5.000],[0.00000000,0.81394749,-0.58093845,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[10.813,39.572,-5.000],[0.00000000,0.81967465,-0.57282936,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.384,38.209,-5.000],[0.00000000,0.82532102,-0.56466381,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[12.417,38.180,-5.000],[0.00000000,0.82532102,-0.56466381,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[14.022,36.788,-5.000],[0.00000000,0.83063404,-0.55681872,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.678,35.458,-5.000],[0.00000000,0.83587250,-0.54892364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[15.715,35.429,-5.000],[0.00000000,0.83587250,-0.54892364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[17.407,34.069,-5.000],[0.00000000,0.84079356,-0.54135588,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.148,32.771,-5.000],[0.00000000,0.84564610,-0.53374401,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[19.188,32.741,-5.000],[0.00000000,0.84564610,-0.53374401,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[20.969,31.414,-5.000],[0.00000000,0.85019884,-0.52646170,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.795,30.148,-5.000],[0.00000000,0.85468887,-0.51914057,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[22.838,30.118,-5.000],[0.00000000,0.85468887,-0.51914057,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[24.707,28.822,-5.000],[0.00000000,0.85889759,-0.51214737,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.617,27.588,-5.000],[0.00000000,0.86304909,-0.50512005,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[26.664,27.558,-5.000],[0.00000000,0.86304909,-0.50512005,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[28.621,26.294,-5.000],[0.00000000,0.86693807,-0.49841587,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.616,25.091,-5.000],[0.00000000,0.87077497,-0.49168176,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[30.665,25.062,-5.000],[0.00000000,0.87077497,-0.49168176,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[32.710,23.829,-5.000],[0.00000000,0.87436797,-0.48526350,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.790,22.657,-5.000],[0.00000000,0.87791366,-0.47881898,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[34.842,22.627,-5.000],[0.00000000,0.87791366,-0.47881898,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[36.974,21.426,-5.000],[0.00000000,0.88123356,-0.47268109,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.139,20.284,-5.000],[0.00000000,0.88451055,-0.46652019,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[39.194,20.255,-5.000],[0.00000000,0.88451055,-0.46652019,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[41.414,19.085,-5.000],[0.00000000,0.88903900,-0.45783147,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.678,18.002,-5.000],[0.00000000,0.89348211,-0.44909879,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.183,15.848,-5.000],[0.00000000,0.89348211,-0.44909879,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[48.876,15.517,-5.000],[0.00000000,0.89420250,-0.44766270,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[50.820,14.588,-3.653],[0.00000000,0.89621265,-0.44362472,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.486,13.392,-1.827],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.153,12.196,0.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[56.153,12.196,5.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.153,12.196,6.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.153,12.196,15.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_246()
    MoveL [[28.275,12.513,6.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.275,12.513,5.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.275,12.513,0.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.606,13.162,-2.737],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.186,13.698,-5.000],[0.00000000,0.97146288,-0.23719164,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[36.937,13.811,-5.000],[0.00000000,0.97151364,-0.23698365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.265,14.481,-5.000],[0.00000000,0.97180565,-0.23578331,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.207,15.092,-5.000],[0.00000000,0.97180565,-0.23578331,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.136,16.010,-5.000],[0.00000000,0.97243168,-0.23318795,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.056,16.991,-5.000],[0.00000000,0.97305078,-0.23059093,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[58.681,17.261,-5.000],[0.00000000,0.97305078,-0.23059093,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[64.600,18.242,-5.000],[0.00000000,0.97373198,-0.22769723,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.507,19.294,-5.000],[0.00000000,0.97440458,-0.22480151,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[71.422,19.457,-5.000],[0.00000000,0.97440458,-0.22480151,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[77.329,20.509,-5.000],[0.00000000,0.97514765,-0.22155599,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.221,21.639,-5.000],[0.00000000,0.97587991,-0.21830802,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[83.675,21.726,-5.000],[0.00000000,0.97587991,-0.21830802,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[89.325,22.810,-5.000],[0.00000000,0.97669237,-0.21464395,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.957,23.979,-5.000],[0.00000000,0.97749106,-0.21097685,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[95.302,24.050,-5.000],[0.00000000,0.97749106,-0.21097685,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[100.589,25.147,-5.000],[0.00000000,0.97838114,-0.20680994,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.858,26.334,-5.000],[0.00000000,0.97925345,-0.20263928,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[106.198,26.410,-5.000],[0.00000000,0.97925345,-0.20263928,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[111.126,27.521,-5.000],[0.00000000,0.98022993,-0.19786178,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.031,28.727,-5.000],[0.00000000,0.98118310,-0.19307957,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[116.684,28.887,-5.000],[0.00000000,0.98118310,-0.19307957,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[120.937,29.933,-5.000],[0.00000000,0.98170257,-0.19042074,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[121.672,30.122,-5.000],[0.00000000,0.98179187,-0.18995981,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[125.178,31.025,-2.737],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.419,32.116,0.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[129.419,32.116,5.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.419,32.116,6.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.419,32.116,15.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_247()
    MoveL [[24.682,19.223,6.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.682,19.223,5.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.682,19.223,0.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[30.278,20.062,-3.537],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.593,20.408,-5.000],[0.00000000,0.97134170,-0.23768738,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.875,20.900,-5.000],[0.00000000,0.97151360,-0.23698381,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.467,21.766,-5.000],[0.00000000,0.97180558,-0.23578363,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.073,22.170,-5.000],[0.00000000,0.97180558,-0.23578363,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.003,23.088,-5.000],[0.00000000,0.97243159,-0.23318833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.922,24.069,-5.000],[0.00000000,0.97305068,-0.23059136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[57.467,24.326,-5.000],[0.00000000,0.97305068,-0.23059136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[63.386,25.307,-5.000],[0.00000000,0.97373186,-0.22769775,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.293,26.359,-5.000],[0.00000000,0.97440444,-0.22480212,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[70.119,26.506,-5.000],[0.00000000,0.97440444,-0.22480212,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[76.026,27.558,-5.000],[0.00000000,0.97514749,-0.22155672,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.919,28.688,-5.000],[0.00000000,0.97587972,-0.21830887,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[82.330,28.767,-5.000],[0.00000000,0.97587972,-0.21830887,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[87.923,29.840,-5.000],[0.00000000,0.97669214,-0.21464499,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.499,30.997,-5.000],[0.00000000,0.97749079,-0.21097808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[93.852,31.070,-5.000],[0.00000000,0.97749079,-0.21097808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[99.076,32.154,-5.000],[0.00000000,0.97838081,-0.20681146,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.280,33.326,-5.000],[0.00000000,0.97925308,-0.20264109,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[104.630,33.405,-5.000],[0.00000000,0.97925308,-0.20264109,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[109.485,34.499,-5.000],[0.00000000,0.98022947,-0.19786405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.317,35.687,-5.000],[0.00000000,0.98118256,-0.19308231,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.150,36.875,-5.000],[0.00000000,0.98170231,-0.19042211,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.364,37.702,-5.000],[0.00000000,0.98204485,-0.18864757,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[123.970,38.116,-3.964],[0.00000000,0.98221484,-0.18776051,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[130.111,39.696,0.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.111,39.696,5.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.111,39.696,6.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.111,39.696,15.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_248()
    MoveL [[26.151,26.691,6.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.151,26.691,5.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.151,26.691,0.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[30.482,27.340,-2.737],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.062,27.877,-5.000],[0.00000000,0.97146281,-0.23719191,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.813,27.989,-5.000],[0.00000000,0.97151356,-0.23698397,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[39.141,28.659,-5.000],[0.00000000,0.97180550,-0.23578395,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.939,29.248,-5.000],[0.00000000,0.97180550,-0.23578395,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.869,30.166,-5.000],[0.00000000,0.97243150,-0.23318871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.788,31.147,-5.000],[0.00000000,0.97305057,-0.23059180,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[56.254,31.390,-5.000],[0.00000000,0.97305057,-0.23059180,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[62.173,32.372,-5.000],[0.00000000,0.97373174,-0.22769827,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.080,33.424,-5.000],[0.00000000,0.97440430,-0.22480273,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[68.817,33.555,-5.000],[0.00000000,0.97440430,-0.22480273,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[74.724,34.607,-5.000],[0.00000000,0.97514732,-0.22155746,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.617,35.737,-5.000],[0.00000000,0.97587953,-0.21830974,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[80.984,35.808,-5.000],[0.00000000,0.97587953,-0.21830974,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[86.521,36.870,-5.000],[0.00000000,0.97669190,-0.21464605,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.042,38.015,-5.000],[0.00000000,0.97749052,-0.21097934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[92.402,38.090,-5.000],[0.00000000,0.97749052,-0.21097934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[97.562,39.160,-5.000],[0.00000000,0.97838049,-0.20681302,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.703,40.318,-5.000],[0.00000000,0.97925269,-0.20264295,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[103.062,40.399,-5.000],[0.00000000,0.97925269,-0.20264295,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[107.843,41.476,-5.000],[0.00000000,0.98022900,-0.19786639,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.603,42.647,-5.000],[0.00000000,0.98118201,-0.19308513,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[113.110,42.771,-5.000],[0.00000000,0.98118201,-0.19308513,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[117.363,43.817,-5.000],[0.00000000,0.98170203,-0.19042352,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[118.098,44.006,-5.000],[0.00000000,0.98179142,-0.18996211,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[121.604,44.909,-2.737],[0.00000000,0.98221484,-0.18776051,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.846,46.000,0.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.846,46.000,5.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.846,46.000,6.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.846,46.000,15.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_249()
    MoveL [[121.408,26.468,6.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.408,26.468,5.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.408,26.468,0.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[118.926,31.347,-3.421],[0.00000000,0.64869703,-0.76104676,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.780,33.598,-5.000],[0.00000000,0.64715819,-0.76235574,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[117.436,34.275,-5.000],[0.00000000,0.64669526,-0.76274848,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[115.977,37.218,-5.000],[0.00000000,0.64468902,-0.76444494,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.519,40.161,-5.000],[0.00000000,0.64125054,-0.76733158,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.113,43.130,-5.000],[0.00000000,0.63779913,-0.77020275,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[112.970,43.433,-5.000],[0.00000000,0.63779913,-0.77020275,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[111.420,46.705,-5.000],[0.00000000,0.63495521,-0.77254895,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.920,50.000,-5.000],[0.00000000,0.63210266,-0.77488466,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[109.779,50.310,-5.000],[0.00000000,0.63210266,-0.77488466,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[108.137,53.914,-5.000],[0.00000000,0.62971259,-0.77682820,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.540,57.538,-5.000],[0.00000000,0.62731655,-0.77876437,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[106.401,57.852,-5.000],[0.00000000,0.62731655,-0.77876437,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[104.666,61.790,-5.000],[0.00000000,0.62528047,-0.78040012,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.971,65.746,-5.000],[0.00000000,0.62324011,-0.78203054,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[102.835,66.064,-5.000],[0.00000000,0.62324011,-0.78203054,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[101.005,70.337,-5.000],[0.00000000,0.62148525,-0.78342586,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.213,74.627,-5.000],[0.00000000,0.61972727,-0.78481725,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[99.079,74.947,-5.000],[0.00000000,0.61972727,-0.78481725,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[97.154,79.557,-5.000],[0.00000000,0.61819943,-0.78602129,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.264,84.182,-5.000],[0.00000000,0.61666925,-0.78722236,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[95.132,84.504,-5.000],[0.00000000,0.61666925,-0.78722236,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[93.111,89.451,-5.000],[0.00000000,0.61532725,-0.78827176,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.123,94.412,-5.000],[0.00000000,0.61398347,-0.78931888,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[90.993,94.736,-5.000],[0.00000000,0.61398347,-0.78931888,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[88.876,100.021,-5.000],[0.00000000,0.61279549,-0.79024154,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.790,105.319,-5.000],[0.00000000,0.61160612,-0.79116240,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.052,107.192,-5.000],[0.00000000,0.61160612,-0.79116240,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.448,111.267,-5.000],[0.00000000,0.61106167,-0.79158299,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[84.172,111.974,-5.000],[0.00000000,0.61096729,-0.79165584,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[82.855,115.347,-2.737],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.262,119.426,0.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[81.262,119.426,5.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.262,119.426,6.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.262,119.426,15.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_250()
    MoveL [[128.957,27.437,6.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.957,27.437,5.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.957,27.437,0.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.330,34.567,-5.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[125.282,34.661,-5.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[123.825,37.525,-5.000],[0.00000000,0.64669301,-0.76275039,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.398,40.404,-5.000],[0.00000000,0.64468452,-0.76444874,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.971,43.283,-5.000],[0.00000000,0.64124705,-0.76733449,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.596,46.187,-5.000],[0.00000000,0.63779666,-0.77020479,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[119.447,46.503,-5.000],[0.00000000,0.63779666,-0.77020479,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[117.923,49.723,-5.000],[0.00000000,0.63495326,-0.77255055,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.446,52.964,-5.000],[0.00000000,0.63210124,-0.77488581,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[116.301,53.283,-5.000],[0.00000000,0.63210124,-0.77488581,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[114.679,56.843,-5.000],[0.00000000,0.62971145,-0.77682912,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.101,60.423,-5.000],[0.00000000,0.62731570,-0.77876506,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[112.960,60.744,-5.000],[0.00000000,0.62731570,-0.77876506,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[111.241,64.645,-5.000],[0.00000000,0.62527977,-0.78040067,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.562,68.564,-5.000],[0.00000000,0.62323958,-0.78203096,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[109.424,68.887,-5.000],[0.00000000,0.62323958,-0.78203096,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[107.607,73.129,-5.000],[0.00000000,0.62148481,-0.78342621,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.829,77.386,-5.000],[0.00000000,0.61972692,-0.78481752,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[105.693,77.711,-5.000],[0.00000000,0.61972692,-0.78481752,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[103.779,82.293,-5.000],[0.00000000,0.61819914,-0.78602152,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.901,86.890,-5.000],[0.00000000,0.61666902,-0.78722254,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[101.768,87.216,-5.000],[0.00000000,0.61666902,-0.78722254,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[99.756,92.139,-5.000],[0.00000000,0.61532706,-0.78827191,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.778,97.076,-5.000],[0.00000000,0.61398331,-0.78931900,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[97.647,97.403,-5.000],[0.00000000,0.61398331,-0.78931900,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[95.538,102.666,-5.000],[0.00000000,0.61279536,-0.79024164,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.461,107.943,-5.000],[0.00000000,0.61160601,-0.79116249,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[93.198,108.609,-5.000],[0.00000000,0.61160601,-0.79116249,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[91.125,113.875,-5.000],[0.00000000,0.61106162,-0.79158303,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.918,116.966,-5.000],[0.00000000,0.61074228,-0.79182945,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.066,119.146,-3.537],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.008,124.418,0.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[87.008,124.418,5.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.008,124.418,6.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.008,124.418,15.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_251()
    MoveL [[134.186,32.969,6.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.186,32.969,5.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.186,32.969,0.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.639,37.975,-3.511],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.558,40.099,-5.000],[0.00000000,0.64717578,-0.76234081,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[130.214,40.775,-5.000],[0.00000000,0.64669066,-0.76275238,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[128.819,43.590,-5.000],[0.00000000,0.64467981,-0.76445271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.424,46.405,-5.000],[0.00000000,0.64124342,-0.76733753,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.080,49.245,-5.000],[0.00000000,0.63779412,-0.77020690,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[125.924,49.573,-5.000],[0.00000000,0.63779412,-0.77020690,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[124.425,52.740,-5.000],[0.00000000,0.63495126,-0.77255220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.972,55.929,-5.000],[0.00000000,0.63209978,-0.77488700,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[122.823,56.256,-5.000],[0.00000000,0.63209978,-0.77488700,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[121.222,59.773,-5.000],[0.00000000,0.62971029,-0.77683007,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.663,63.309,-5.000],[0.00000000,0.62731482,-0.77876576,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[119.519,63.637,-5.000],[0.00000000,0.62731482,-0.77876576,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[117.816,67.500,-5.000],[0.00000000,0.62527906,-0.78040124,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.153,71.382,-5.000],[0.00000000,0.62323903,-0.78203140,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[116.013,71.710,-5.000],[0.00000000,0.62323903,-0.78203140,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[114.210,75.920,-5.000],[0.00000000,0.62148436,-0.78342657,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.445,80.146,-5.000],[0.00000000,0.61972657,-0.78481780,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[112.307,80.475,-5.000],[0.00000000,0.61972657,-0.78481780,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[110.405,85.030,-5.000],[0.00000000,0.61819885,-0.78602175,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.538,89.599,-5.000],[0.00000000,0.61666878,-0.78722272,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[108.403,89.928,-5.000],[0.00000000,0.61666878,-0.78722272,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[106.401,94.827,-5.000],[0.00000000,0.61532686,-0.78827207,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.433,99.740,-5.000],[0.00000000,0.61398316,-0.78931913,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[104.301,100.070,-5.000],[0.00000000,0.61398316,-0.78931913,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[102.200,105.312,-5.000],[0.00000000,0.61279522,-0.79024175,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.131,110.567,-5.000],[0.00000000,0.61160590,-0.79116258,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[99.407,112.408,-5.000],[0.00000000,0.61160590,-0.79116258,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[97.802,116.483,-5.000],[0.00000000,0.61106156,-0.79158308,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[97.526,117.190,-5.000],[0.00000000,0.61096720,-0.79165591,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[96.209,120.562,-2.737],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.616,124.642,0.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[94.616,124.642,5.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.616,124.642,6.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.616,124.642,15.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_252()
    MoveL [[81.432,60.771,6.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.432,60.771,5.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.432,60.771,0.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[85.514,62.357,-2.737],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.889,63.669,-5.000],[0.00000000,0.13320127,0.99108901,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[89.596,63.943,-5.000],[0.00000000,0.13404249,0.99097559,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[93.709,65.449,-5.000],[0.00000000,0.13889459,0.99030717,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.677,66.902,-5.000],[0.00000000,0.13889459,0.99030717,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.312,68.966,-5.000],[0.00000000,0.14828979,0.98894395,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.020,70.813,-5.000],[0.00000000,0.15767162,0.98749160,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.813,71.717,-5.000],[0.00000000,0.15767162,0.98749160,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.521,73.565,-5.000],[0.00000000,0.16664332,0.98601724,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.293,75.204,-5.000],[0.00000000,0.17560125,0.98446138,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.454,76.101,-5.000],[0.00000000,0.17560125,0.98446138,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.226,77.740,-5.000],[0.00000000,0.18415237,0.98289771,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.051,79.177,-5.000],[0.00000000,0.19268957,0.98125977,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.601,80.053,-5.000],[0.00000000,0.19268957,0.98125977,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.426,81.490,-5.000],[0.00000000,0.20082716,0.97962669,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.296,82.733,-5.000],[0.00000000,0.20895091,0.97792613,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.838,83.907,-5.000],[0.00000000,0.20895091,0.97792613,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.123,84.814,-5.000],[0.00000000,0.21286541,0.97708153,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[163.868,84.960,-5.000],[0.00000000,0.21354347,0.97693356,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[167.421,85.653,-2.737],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.720,86.492,0.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[171.720,86.492,5.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.720,86.492,6.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.720,86.492,15.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_253()
    MoveL [[76.450,66.526,6.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.450,66.526,5.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.450,66.526,0.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[81.725,68.575,-3.537],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.907,69.423,-5.000],[0.00000000,0.13119553,0.99135651,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.000,70.625,-5.000],[0.00000000,0.13404155,0.99097571,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.314,72.571,-5.000],[0.00000000,0.13889271,0.99030743,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.342,73.680,-5.000],[0.00000000,0.13889271,0.99030743,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.976,75.743,-5.000],[0.00000000,0.14828796,0.98894422,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.685,77.590,-5.000],[0.00000000,0.15766985,0.98749188,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.731,78.576,-5.000],[0.00000000,0.15766985,0.98749188,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.440,80.424,-5.000],[0.00000000,0.16664162,0.98601753,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.212,82.063,-5.000],[0.00000000,0.17559961,0.98446167,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.618,83.030,-5.000],[0.00000000,0.17559961,0.98446167,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.390,84.669,-5.000],[0.00000000,0.18415080,0.98289800,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.215,86.106,-5.000],[0.00000000,0.19268807,0.98126006,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.001,87.041,-5.000],[0.00000000,0.19268807,0.98126006,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.826,88.478,-5.000],[0.00000000,0.20082573,0.97962698,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.696,89.721,-5.000],[0.00000000,0.20894955,0.97792642,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.214,90.678,-5.000],[0.00000000,0.20894955,0.97792642,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.750,91.850,-5.000],[0.00000000,0.21286473,0.97708168,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.007,92.485,-5.000],[0.00000000,0.21515885,0.97657907,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.304,92.934,-3.537],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.859,94.017,0.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[172.859,94.017,5.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.859,94.017,6.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.859,94.017,15.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_254()
    MoveL [[76.240,74.134,6.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.240,74.134,5.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.240,74.134,0.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[80.322,75.720,-2.737],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.696,77.032,-5.000],[0.00000000,0.13319974,0.99108921,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[84.404,77.307,-5.000],[0.00000000,0.13404064,0.99097584,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[88.516,78.812,-5.000],[0.00000000,0.13889089,0.99030769,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.007,80.457,-5.000],[0.00000000,0.13889089,0.99030769,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.641,82.520,-5.000],[0.00000000,0.14828620,0.98894449,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.350,84.368,-5.000],[0.00000000,0.15766814,0.98749216,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.650,85.436,-5.000],[0.00000000,0.15766814,0.98749216,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.358,87.283,-5.000],[0.00000000,0.16663997,0.98601781,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.130,88.922,-5.000],[0.00000000,0.17559803,0.98446195,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.781,89.959,-5.000],[0.00000000,0.17559803,0.98446195,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.553,91.598,-5.000],[0.00000000,0.18414928,0.98289829,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.379,93.035,-5.000],[0.00000000,0.19268661,0.98126035,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.401,94.028,-5.000],[0.00000000,0.19268661,0.98126035,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.226,95.465,-5.000],[0.00000000,0.20082434,0.97962727,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.096,96.708,-5.000],[0.00000000,0.20894823,0.97792670,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.093,97.978,-5.000],[0.00000000,0.20894823,0.97792670,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.377,98.886,-5.000],[0.00000000,0.21286407,0.97708182,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[161.122,99.031,-5.000],[0.00000000,0.21354236,0.97693381,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[164.676,99.724,-2.737],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.974,100.563,0.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[168.974,100.563,5.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.974,100.563,6.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.974,100.563,15.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_255()
    MoveL [[128.559,77.247,6.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.559,77.247,5.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.559,77.247,0.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.036,80.859,-2.737],[0.00000000,0.16922634,-0.98557722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.083,83.846,-5.000],[0.00000000,0.17132259,-0.98521499,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[133.512,84.472,-5.000],[0.00000000,0.17176194,-0.98513849,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[135.951,88.109,-5.000],[0.00000000,0.17429641,-0.98469323,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.780,93.818,-5.000],[0.00000000,0.17429641,-0.98469323,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.122,98.802,-5.000],[0.00000000,0.17918503,-0.98381539,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.364,103.850,-5.000],[0.00000000,0.18406923,-0.98291328,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.422,108.612,-5.000],[0.00000000,0.18406923,-0.98291328,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.664,113.660,-5.000],[0.00000000,0.18872333,-0.98203030,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.810,118.769,-5.000],[0.00000000,0.19337319,-0.98112528,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.842,125.318,-5.000],[0.00000000,0.19337319,-0.98112528,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.138,129.048,-5.000],[0.00000000,0.19561604,-0.98068056,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[162.530,129.698,-5.000],[0.00000000,0.19600463,-0.98060297,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[164.400,132.798,-2.737],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.662,136.548,0.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[166.662,136.548,5.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.662,136.548,6.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.662,136.548,15.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_256()
    MoveL [[121.200,79.190,6.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.200,79.190,5.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.200,79.190,0.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.400,83.858,-3.537],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.724,85.788,-5.000],[0.00000000,0.17027541,-0.98539651,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.600,88.525,-5.000],[0.00000000,0.17176219,-0.98513844,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.752,93.225,-5.000],[0.00000000,0.17429691,-0.98469314,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.787,97.751,-5.000],[0.00000000,0.17429691,-0.98469314,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.129,102.734,-5.000],[0.00000000,0.17918550,-0.98381531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.371,107.783,-5.000],[0.00000000,0.18406967,-0.98291320,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.353,112.427,-5.000],[0.00000000,0.18406967,-0.98291320,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.595,117.476,-5.000],[0.00000000,0.18872375,-0.98203022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.741,122.585,-5.000],[0.00000000,0.19337358,-0.98112520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.033,127.931,-5.000],[0.00000000,0.19337358,-0.98112520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.000,132.750,-5.000],[0.00000000,0.19561623,-0.98068052,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.714,135.591,-5.000],[0.00000000,0.19693076,-0.98041740,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.923,137.596,-3.537],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.846,142.442,0.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[161.846,142.442,5.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.846,142.442,6.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.846,142.442,15.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_257()
    MoveL [[116.735,85.354,6.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.735,85.354,5.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.735,85.354,0.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[119.211,88.966,-2.737],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.259,91.953,-5.000],[0.00000000,0.17132301,-0.98521491,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[121.688,92.578,-5.000],[0.00000000,0.17176245,-0.98513840,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[124.127,96.216,-5.000],[0.00000000,0.17429743,-0.98469305,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.793,101.683,-5.000],[0.00000000,0.17429743,-0.98469305,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.135,106.666,-5.000],[0.00000000,0.17918599,-0.98381522,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.377,111.715,-5.000],[0.00000000,0.18407012,-0.98291311,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.285,116.242,-5.000],[0.00000000,0.18407012,-0.98291311,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.527,121.291,-5.000],[0.00000000,0.18872417,-0.98203014,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.673,126.400,-5.000],[0.00000000,0.19337398,-0.98112512,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.566,132.723,-5.000],[0.00000000,0.19337398,-0.98112512,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.862,136.452,-5.000],[0.00000000,0.19561643,-0.98068048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[150.254,137.102,-5.000],[0.00000000,0.19600496,-0.98060290,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[152.124,140.203,-2.737],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.386,143.953,0.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.386,143.953,5.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.386,143.953,6.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.386,143.953,15.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_258()
    MoveL [[185.159,174.225,6.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.159,174.225,5.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.159,174.225,0.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.166,178.487,-2.737],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.999,182.011,-5.000],[0.00000000,0.34520028,-0.93852905,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[187.174,182.749,-5.000],[0.00000000,0.34480131,-0.93867569,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[188.223,187.001,-5.000],[0.00000000,0.34249801,-0.93951856,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[188.422,187.807,-5.000],[0.00000000,0.34249801,-0.93951856,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[189.515,192.234,-5.000],[0.00000000,0.33736527,-0.94137382,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.704,196.635,-5.000],[0.00000000,0.33222249,-0.94320105,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[190.787,196.944,-5.000],[0.00000000,0.33222249,-0.94320105,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.892,201.037,-5.000],[0.00000000,0.32623378,-0.94528912,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.101,205.100,-5.000],[0.00000000,0.32023196,-0.94733916,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[193.190,205.401,-5.000],[0.00000000,0.32023196,-0.94733916,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[194.310,209.164,-5.000],[0.00000000,0.31316505,-0.94969871,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.541,212.892,-5.000],[0.00000000,0.30608077,-0.95200555,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[195.636,213.181,-5.000],[0.00000000,0.30608077,-0.95200555,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[196.772,216.620,-5.000],[0.00000000,0.29763451,-0.95467989,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.029,220.017,-5.000],[0.00000000,0.28916489,-0.95727931,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[198.131,220.291,-5.000],[0.00000000,0.28916489,-0.95727931,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[199.286,223.414,-5.000],[0.00000000,0.27892421,-0.96031312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.574,226.485,-5.000],[0.00000000,0.26865171,-0.96323738,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[201.259,228.117,-5.000],[0.00000000,0.26865171,-0.96323738,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[201.862,229.557,-5.000],[0.00000000,0.25946514,-0.96575247,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[202.520,230.972,-5.000],[0.00000000,0.25025503,-0.96817995,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[202.548,231.032,-5.000],[0.00000000,0.25025503,-0.96817995,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[203.178,232.387,-5.000],[0.00000000,0.24322268,-0.96997048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[203.847,233.724,-5.000],[0.00000000,0.23617752,-0.97170993,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[204.517,235.060,-5.000],[0.00000000,0.23235557,-0.97263091,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.867,235.733,-5.000],[0.00000000,0.23041331,-0.97309286,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[205.207,236.386,-4.540],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_43, tBrush \WObj:=wCanvas;
    MoveL [[208.561,242.829,0.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.561,242.829,5.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.561,242.829,6.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.561,242.829,15.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_259()
    MoveL [[191.546,170.085,6.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.546,170.085,5.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.546,170.085,0.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.043,176.417,-4.067],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[193.387,177.871,-5.000],[0.00000000,0.34638891,-0.93809100,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[194.150,181.100,-5.000],[0.00000000,0.34480256,-0.93867523,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.303,185.772,-5.000],[0.00000000,0.34250050,-0.93951764,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[195.384,186.098,-5.000],[0.00000000,0.34250050,-0.93951764,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[196.456,190.443,-5.000],[0.00000000,0.33736844,-0.94137269,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.623,194.764,-5.000],[0.00000000,0.33222632,-0.94319970,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[197.710,195.086,-5.000],[0.00000000,0.33222632,-0.94319970,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[198.789,199.084,-5.000],[0.00000000,0.32623873,-0.94528741,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.970,203.053,-5.000],[0.00000000,0.32023802,-0.94733712,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[200.064,203.370,-5.000],[0.00000000,0.32023802,-0.94733712,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[201.151,207.022,-5.000],[0.00000000,0.31317302,-0.94969609,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.345,210.640,-5.000],[0.00000000,0.30609064,-0.95200237,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[202.448,210.950,-5.000],[0.00000000,0.30609064,-0.95200237,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[203.540,214.258,-5.000],[0.00000000,0.29764775,-0.95467577,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.749,217.524,-5.000],[0.00000000,0.28918151,-0.95727428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[204.860,217.826,-5.000],[0.00000000,0.28918151,-0.95727428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[205.957,220.791,-5.000],[0.00000000,0.27894700,-0.96030650,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.180,223.706,-5.000],[0.00000000,0.26868071,-0.96322930,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[207.837,225.273,-5.000],[0.00000000,0.26868071,-0.96322930,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[208.402,226.622,-5.000],[0.00000000,0.25948528,-0.96574706,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[209.019,227.948,-5.000],[0.00000000,0.25026626,-0.96817705,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[209.051,228.018,-5.000],[0.00000000,0.25026626,-0.96817705,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[209.635,229.274,-5.000],[0.00000000,0.24323590,-0.96996716,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[210.255,230.512,-5.000],[0.00000000,0.23619273,-0.97170623,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[210.875,231.750,-5.000],[0.00000000,0.23236318,-0.97262909,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[211.514,232.978,-5.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[212.407,234.693,-5.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[216.101,241.789,0.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[216.101,241.789,5.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[216.101,241.789,6.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[216.101,241.789,15.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_260()
    MoveL [[199.111,170.927,6.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.111,170.927,5.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.111,170.927,0.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.118,175.189,-2.737],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.951,178.712,-5.000],[0.00000000,0.34520237,-0.93852828,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[201.126,179.451,-5.000],[0.00000000,0.34480385,-0.93867476,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[202.175,183.703,-5.000],[0.00000000,0.34250308,-0.93951671,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[202.345,184.390,-5.000],[0.00000000,0.34250308,-0.93951671,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[203.397,188.653,-5.000],[0.00000000,0.33737171,-0.94137151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.542,192.892,-5.000],[0.00000000,0.33223031,-0.94319829,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[204.632,193.228,-5.000],[0.00000000,0.33223031,-0.94319829,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[205.686,197.131,-5.000],[0.00000000,0.32624390,-0.94528563,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.839,201.005,-5.000],[0.00000000,0.32024437,-0.94733497,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[206.938,201.340,-5.000],[0.00000000,0.32024437,-0.94733497,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[207.992,204.880,-5.000],[0.00000000,0.31318143,-0.94969331,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.150,208.388,-5.000],[0.00000000,0.30610113,-0.95199900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[209.259,208.720,-5.000],[0.00000000,0.30610113,-0.95199900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[210.308,211.895,-5.000],[0.00000000,0.29766199,-0.95467133,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.468,215.031,-5.000],[0.00000000,0.28919952,-0.95726884,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[211.590,215.361,-5.000],[0.00000000,0.28919952,-0.95726884,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[212.628,218.168,-5.000],[0.00000000,0.27897212,-0.96029920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.785,220.927,-5.000],[0.00000000,0.26871298,-0.96322029,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[214.415,222.429,-5.000],[0.00000000,0.26871298,-0.96322029,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[214.942,223.687,-5.000],[0.00000000,0.25950786,-0.96574099,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[215.517,224.924,-5.000],[0.00000000,0.25027911,-0.96817373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[215.554,225.004,-5.000],[0.00000000,0.25027911,-0.96817373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[216.092,226.160,-5.000],[0.00000000,0.24325124,-0.96996332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[216.663,227.300,-5.000],[0.00000000,0.23621057,-0.97170189,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[217.233,228.440,-5.000],[0.00000000,0.23237211,-0.97262696,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[217.584,229.113,-5.000],[0.00000000,0.23008506,-0.97317052,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[217.822,229.571,-4.678],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[221.278,236.209,0.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.278,236.209,5.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.278,236.209,6.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.278,236.209,15.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_261()
    MoveL [[210.998,207.654,6.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.998,207.654,5.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.998,207.654,0.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[213.596,204.129,-2.737],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.745,201.214,-5.000],[0.00000000,0.70869430,-0.70551569,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[216.195,200.603,-5.000],[0.00000000,0.70861636,-0.70559398,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[218.785,197.072,-5.000],[0.00000000,0.70816646,-0.70604552,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.994,195.423,-5.000],[0.00000000,0.70816646,-0.70604552,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.353,190.842,-5.000],[0.00000000,0.70717643,-0.70703712,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.686,186.242,-5.000],[0.00000000,0.70618502,-0.70802734,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[226.904,185.942,-5.000],[0.00000000,0.70618502,-0.70802734,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[230.019,181.642,-5.000],[0.00000000,0.70505150,-0.70915610,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.107,177.323,-5.000],[0.00000000,0.70391618,-0.71028305,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[233.323,177.022,-5.000],[0.00000000,0.70391618,-0.71028305,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[236.195,173.004,-5.000],[0.00000000,0.70260569,-0.71157940,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.039,168.964,-5.000],[0.00000000,0.70129281,-0.71287334,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[239.251,168.663,-5.000],[0.00000000,0.70129281,-0.71287334,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[241.882,164.925,-5.000],[0.00000000,0.69976062,-0.71437740,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.481,161.165,-5.000],[0.00000000,0.69822522,-0.71587816,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[245.464,159.742,-5.000],[0.00000000,0.69822522,-0.71587816,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[245.613,159.526,-4.836],[0.00000000,0.69822522,-0.71587816,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[247.079,157.404,-3.224],[0.00000000,0.69352348,-0.72043402,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[248.490,155.245,-1.612],[0.00000000,0.68879202,-0.72495900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.085,0.000],[0.00000000,0.68879202,-0.72495900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.085,5.000],[0.00000000,0.68879202,-0.72495900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.085,6.000],[0.00000000,0.68879202,-0.72495900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.085,15.000],[0.00000000,0.68879202,-0.72495900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_262()
    MoveL [[203.709,205.460,6.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.709,205.460,5.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.709,205.460,0.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.067,200.905,-3.537],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.456,199.021,-5.000],[0.00000000,0.70888004,-0.70532906,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.425,196.350,-5.000],[0.00000000,0.70861640,-0.70559393,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.771,191.786,-5.000],[0.00000000,0.70816655,-0.70604543,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[214.214,191.182,-5.000],[0.00000000,0.70816655,-0.70604543,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[217.560,186.619,-5.000],[0.00000000,0.70717654,-0.70703701,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.881,182.036,-5.000],[0.00000000,0.70618516,-0.70802721,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[221.101,181.733,-5.000],[0.00000000,0.70618516,-0.70802721,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[224.202,177.454,-5.000],[0.00000000,0.70505167,-0.70915594,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.276,173.155,-5.000],[0.00000000,0.70391638,-0.71028285,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[227.493,172.850,-5.000],[0.00000000,0.70391638,-0.71028285,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[230.349,168.855,-5.000],[0.00000000,0.70260594,-0.71157915,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.176,164.839,-5.000],[0.00000000,0.70129312,-0.71287304,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[233.391,164.534,-5.000],[0.00000000,0.70129312,-0.71287304,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[236.003,160.823,-5.000],[0.00000000,0.69976103,-0.71437700,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.583,157.090,-5.000],[0.00000000,0.69822572,-0.71587768,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[238.795,156.783,-5.000],[0.00000000,0.69822572,-0.71587768,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[241.163,153.357,-5.000],[0.00000000,0.69641096,-0.71764321,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.495,149.908,-5.000],[0.00000000,0.69459174,-0.71940414,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[243.720,149.576,-5.000],[0.00000000,0.69459174,-0.71940414,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[245.564,146.848,-5.000],[0.00000000,0.69093048,-0.72292120,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[245.828,146.458,-4.706],[0.00000000,0.69040541,-0.72342268,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[247.864,143.292,-2.353],[0.00000000,0.68619583,-0.72741685,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,140.125,0.000],[0.00000000,0.68619583,-0.72741685,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,140.125,5.000],[0.00000000,0.68619583,-0.72741685,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,140.125,6.000],[0.00000000,0.68619583,-0.72741685,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,140.125,15.000],[0.00000000,0.68619583,-0.72741685,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_263()
    MoveL [[199.458,199.147,6.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.458,199.147,5.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.458,199.147,0.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[202.056,195.622,-2.737],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.205,192.707,-5.000],[0.00000000,0.70869437,-0.70551562,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.655,192.097,-5.000],[0.00000000,0.70861645,-0.70559389,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.245,188.565,-5.000],[0.00000000,0.70816664,-0.70604533,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.435,186.942,-5.000],[0.00000000,0.70816664,-0.70604533,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.768,182.396,-5.000],[0.00000000,0.70717666,-0.70703690,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.076,177.831,-5.000],[0.00000000,0.70618529,-0.70802707,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[215.298,177.525,-5.000],[0.00000000,0.70618529,-0.70802707,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[218.385,173.266,-5.000],[0.00000000,0.70505184,-0.70915577,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.444,168.986,-5.000],[0.00000000,0.70391658,-0.71028265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[221.664,168.679,-5.000],[0.00000000,0.70391658,-0.71028265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[224.504,164.707,-5.000],[0.00000000,0.70260620,-0.71157890,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.314,160.714,-5.000],[0.00000000,0.70129343,-0.71287273,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[227.532,160.405,-5.000],[0.00000000,0.70129343,-0.71287273,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[230.124,156.721,-5.000],[0.00000000,0.69976144,-0.71437660,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.685,153.016,-5.000],[0.00000000,0.69822623,-0.71587718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[232.901,152.704,-5.000],[0.00000000,0.69822623,-0.71587718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[235.246,149.311,-5.000],[0.00000000,0.69641164,-0.71764255,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.557,145.894,-5.000],[0.00000000,0.69459259,-0.71940332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[237.770,145.578,-5.000],[0.00000000,0.69459259,-0.71940332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[239.867,142.477,-5.000],[0.00000000,0.69240999,-0.72150426,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.927,139.350,-5.000],[0.00000000,0.69022104,-0.72359859,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.986,136.224,-5.000],[0.00000000,0.68895314,-0.72480589,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[244.399,135.587,-5.000],[0.00000000,0.68869585,-0.72505036,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[246.024,133.083,-3.134],[0.00000000,0.68768313,-0.72601096,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[248.753,128.876,0.000],[0.00000000,0.68768313,-0.72601096,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[248.753,128.876,5.000],[0.00000000,0.68768313,-0.72601096,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[248.753,128.876,6.000],[0.00000000,0.68768313,-0.72601096,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[248.753,128.876,15.000],[0.00000000,0.68768313,-0.72601096,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_264()
    MoveL [[249.900,145.487,6.000],[0.00000000,0.91249640,-0.40908474,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,145.487,5.000],[0.00000000,0.91249640,-0.40908474,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,145.487,0.000],[0.00000000,0.91249640,-0.40908474,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[246.037,146.324,-2.471],[0.00000000,0.91249640,-0.40908474,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.173,147.160,-4.941],[0.00000000,0.91169878,-0.41085926,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[242.081,147.181,-5.000],[0.00000000,0.91167972,-0.41090155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[238.316,148.026,-5.000],[0.00000000,0.91089771,-0.41263223,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.313,148.477,-5.000],[0.00000000,0.91089771,-0.41263223,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.135,149.640,-5.000],[0.00000000,0.90852718,-0.41782575,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.985,150.921,-5.000],[0.00000000,0.90612704,-0.42300566,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[225.647,151.005,-5.000],[0.00000000,0.90612704,-0.42300566,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[220.835,152.202,-5.000],[0.00000000,0.90337010,-0.42886182,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.057,153.523,-5.000],[0.00000000,0.90057532,-0.43470000,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[215.722,153.616,-5.000],[0.00000000,0.90057532,-0.43470000,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[211.278,154.844,-5.000],[0.00000000,0.89733840,-0.44134318,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.872,156.204,-5.000],[0.00000000,0.89405247,-0.44796225,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[206.542,156.306,-5.000],[0.00000000,0.89405247,-0.44796225,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[202.466,157.563,-5.000],[0.00000000,0.89021228,-0.45554592,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.435,158.958,-5.000],[0.00000000,0.88630777,-0.46309668,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[198.111,159.071,-5.000],[0.00000000,0.88630777,-0.46309668,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[194.405,160.354,-5.000],[0.00000000,0.88170005,-0.47181037,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.753,161.782,-5.000],[0.00000000,0.87700666,-0.48047822,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[190.435,161.906,-5.000],[0.00000000,0.87700666,-0.48047822,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[187.100,163.210,-5.000],[0.00000000,0.87141028,-0.49055491,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.830,164.666,-5.000],[0.00000000,0.86569813,-0.50056643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[182.078,165.445,-5.000],[0.00000000,0.86569813,-0.50056643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[180.559,166.122,-5.000],[0.00000000,0.86065401,-0.50919021,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[179.068,166.858,-5.000],[0.00000000,0.85552400,-0.51776316,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[178.992,166.895,-5.000],[0.00000000,0.85552400,-0.51776316,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[177.577,167.595,-5.000],[0.00000000,0.85166882,-0.52408036,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[176.182,168.335,-5.000],[0.00000000,0.84776699,-0.53036886,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[174.788,169.076,-5.000],[0.00000000,0.84566178,-0.53371917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[174.124,169.443,-5.000],[0.00000000,0.84464512,-0.53532665,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[173.406,169.839,-4.488],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[167.119,173.308,0.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[167.119,173.308,5.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.119,173.308,6.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.119,173.308,15.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_265()
    MoveL [[249.900,138.157,6.000],[0.00000000,0.91258416,-0.40888892,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,138.157,5.000],[0.00000000,0.91258416,-0.40888892,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,138.157,0.000],[0.00000000,0.91258416,-0.40888892,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[245.287,139.153,-2.949],[0.00000000,0.91258416,-0.40888892,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.080,139.846,-5.000],[0.00000000,0.91199930,-0.41019176,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[240.675,140.150,-5.000],[0.00000000,0.91174241,-0.41076243,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[236.071,141.184,-5.000],[0.00000000,0.91089682,-0.41263421,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[234.749,141.481,-5.000],[0.00000000,0.91089682,-0.41263421,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[229.486,142.664,-5.000],[0.00000000,0.90852607,-0.41782816,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.252,143.966,-5.000],[0.00000000,0.90612572,-0.42300849,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[223.925,144.047,-5.000],[0.00000000,0.90612572,-0.42300849,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[219.018,145.268,-5.000],[0.00000000,0.90336845,-0.42886529,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.144,146.616,-5.000],[0.00000000,0.90057333,-0.43470412,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[213.823,146.704,-5.000],[0.00000000,0.90057333,-0.43470412,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[209.269,147.963,-5.000],[0.00000000,0.89733588,-0.44134829,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.755,149.356,-5.000],[0.00000000,0.89404942,-0.44796835,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[204.441,149.453,-5.000],[0.00000000,0.89404942,-0.44796835,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[200.240,150.749,-5.000],[0.00000000,0.89020836,-0.45555359,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.086,152.187,-5.000],[0.00000000,0.88630295,-0.46310590,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[195.782,152.293,-5.000],[0.00000000,0.88630295,-0.46310590,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.932,153.626,-5.000],[0.00000000,0.88169377,-0.47182211,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.137,155.109,-5.000],[0.00000000,0.87699887,-0.48049244,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[187.844,155.224,-5.000],[0.00000000,0.87699887,-0.48049244,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[184.343,156.593,-5.000],[0.00000000,0.87139996,-0.49057325,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.908,158.122,-5.000],[0.00000000,0.86568518,-0.50058882,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.086,158.933,-5.000],[0.00000000,0.86568518,-0.50058882,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[177.474,159.651,-5.000],[0.00000000,0.86064507,-0.50920533,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[175.892,160.433,-5.000],[0.00000000,0.85551919,-0.51777110,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[175.825,160.466,-5.000],[0.00000000,0.85551919,-0.51777110,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[174.309,161.214,-5.000],[0.00000000,0.85166326,-0.52408939,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[172.817,162.007,-5.000],[0.00000000,0.84776068,-0.53037896,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[171.325,162.800,-5.000],[0.00000000,0.84565860,-0.53372420,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[169.845,163.616,-5.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[168.420,164.403,-5.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[161.415,168.268,0.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[161.415,168.268,5.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.415,168.268,6.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.415,168.268,15.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_266()
    MoveL [[247.742,131.309,6.000],[0.00000000,0.91303637,-0.40787816,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.742,131.309,5.000],[0.00000000,0.91303637,-0.40787816,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.742,131.309,0.000],[0.00000000,0.91303637,-0.40787816,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.460,132.225,-2.737],[0.00000000,0.91303637,-0.40787816,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.919,132.981,-5.000],[0.00000000,0.91215464,-0.40984622,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[239.177,133.140,-5.000],[0.00000000,0.91196926,-0.41025855,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[234.904,134.100,-5.000],[0.00000000,0.91089594,-0.41263614,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[233.185,134.486,-5.000],[0.00000000,0.91089594,-0.41263614,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[227.838,135.688,-5.000],[0.00000000,0.90852500,-0.41783050,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.519,137.011,-5.000],[0.00000000,0.90612444,-0.42301124,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[222.204,137.089,-5.000],[0.00000000,0.90612444,-0.42301124,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[217.200,138.334,-5.000],[0.00000000,0.90336686,-0.42886865,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.230,139.708,-5.000],[0.00000000,0.90057142,-0.43470808,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[211.924,139.793,-5.000],[0.00000000,0.90057142,-0.43470808,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[207.261,141.082,-5.000],[0.00000000,0.89733348,-0.44135318,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.638,142.509,-5.000],[0.00000000,0.89404651,-0.44797416,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[202.341,142.600,-5.000],[0.00000000,0.89404651,-0.44797416,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[198.015,143.935,-5.000],[0.00000000,0.89020465,-0.45556084,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.737,145.416,-5.000],[0.00000000,0.88629842,-0.46311459,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[193.453,145.515,-5.000],[0.00000000,0.88629842,-0.46311459,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[189.458,146.898,-5.000],[0.00000000,0.88168791,-0.47183306,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.522,148.437,-5.000],[0.00000000,0.87699164,-0.48050564,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[185.254,148.542,-5.000],[0.00000000,0.87699164,-0.48050564,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[181.585,149.976,-5.000],[0.00000000,0.87139050,-0.49059005,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.987,151.579,-5.000],[0.00000000,0.86567341,-0.50060917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.094,152.422,-5.000],[0.00000000,0.86567341,-0.50060917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[174.389,153.181,-5.000],[0.00000000,0.86063697,-0.50921901,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[172.716,154.007,-5.000],[0.00000000,0.85551491,-0.51777818,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[172.657,154.036,-5.000],[0.00000000,0.85551491,-0.51777818,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[171.042,154.834,-5.000],[0.00000000,0.85165836,-0.52409736,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[169.452,155.679,-5.000],[0.00000000,0.84775514,-0.53038781,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[167.862,156.524,-5.000],[0.00000000,0.84565582,-0.53372862,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[167.197,156.890,-5.000],[0.00000000,0.84476700,-0.53513430,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[166.285,157.394,-4.349],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[160.193,160.755,0.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[160.193,160.755,5.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.193,160.755,6.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.193,160.755,15.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_267()
    MoveL [[184.119,170.390,6.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.119,170.390,5.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.119,170.390,0.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.017,173.481,-2.737],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.453,176.037,-5.000],[0.00000000,0.75826113,-0.65195096,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[177.915,176.572,-5.000],[0.00000000,0.75778548,-0.65250377,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[174.865,179.716,-5.000],[0.00000000,0.75503301,-0.65568678,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.962,181.677,-5.000],[0.00000000,0.75503301,-0.65568678,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.784,185.984,-5.000],[0.00000000,0.74916804,-0.66237999,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.762,190.436,-5.000],[0.00000000,0.74324373,-0.66902074,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[164.319,190.925,-5.000],[0.00000000,0.74324373,-0.66902074,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[160.297,195.378,-5.000],[0.00000000,0.73679337,-0.67611799,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.448,199.981,-5.000],[0.00000000,0.73027523,-0.68315305,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[156.243,200.226,-5.000],[0.00000000,0.73027523,-0.68315305,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[152.455,204.757,-5.000],[0.00000000,0.72317674,-0.69066301,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.858,209.440,-5.000],[0.00000000,0.71600103,-0.69809922,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[148.738,209.596,-5.000],[0.00000000,0.71600103,-0.69809922,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[145.260,214.124,-5.000],[0.00000000,0.70818882,-0.70602308,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.987,218.802,-5.000],[0.00000000,0.70028893,-0.71385952,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[141.882,218.953,-5.000],[0.00000000,0.70028893,-0.71385952,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[138.713,223.481,-5.000],[0.00000000,0.69169656,-0.72218825,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.765,228.156,-5.000],[0.00000000,0.68300514,-0.73041357,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[135.153,229.126,-5.000],[0.00000000,0.68300514,-0.73041357,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[132.817,232.830,-5.000],[0.00000000,0.67838540,-0.73470623,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[132.429,233.482,-5.000],[0.00000000,0.67758203,-0.73544721,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[130.575,236.593,-2.737],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.333,240.355,0.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[128.333,240.355,5.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.333,240.355,6.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.333,240.355,15.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_268()
    MoveL [[190.992,173.661,6.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.992,173.661,5.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.992,173.661,0.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.984,177.655,-3.537],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.325,179.308,-5.000],[0.00000000,0.75939358,-0.65063153,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.975,181.650,-5.000],[0.00000000,0.75778646,-0.65250263,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.034,185.712,-5.000],[0.00000000,0.75503498,-0.65568451,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[178.193,186.578,-5.000],[0.00000000,0.75503498,-0.65568451,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[174.015,190.885,-5.000],[0.00000000,0.74917023,-0.66237751,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.993,195.337,-5.000],[0.00000000,0.74324615,-0.66901806,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[169.708,195.652,-5.000],[0.00000000,0.74324615,-0.66901806,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[165.705,200.082,-5.000],[0.00000000,0.73679606,-0.67611506,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.876,204.662,-5.000],[0.00000000,0.73027819,-0.68314988,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[161.736,204.829,-5.000],[0.00000000,0.73027819,-0.68314988,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[158.047,209.242,-5.000],[0.00000000,0.72318003,-0.69065958,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.543,213.804,-5.000],[0.00000000,0.71600464,-0.69809552,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[154.416,213.968,-5.000],[0.00000000,0.71600464,-0.69809552,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[151.039,218.365,-5.000],[0.00000000,0.70819279,-0.70601910,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.860,222.908,-5.000],[0.00000000,0.70029327,-0.71385526,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[147.748,223.069,-5.000],[0.00000000,0.70029327,-0.71385526,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[144.682,227.451,-5.000],[0.00000000,0.69170130,-0.72218371,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.828,231.976,-5.000],[0.00000000,0.68301029,-0.73040875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.975,236.500,-5.000],[0.00000000,0.67838799,-0.73470384,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.276,239.351,-5.000],[0.00000000,0.67550689,-0.73735368,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.237,241.095,-3.731],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.181,246.223,0.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.181,246.223,5.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.181,246.223,6.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.181,246.223,15.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_269()
    MoveL [[194.239,180.545,6.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.239,180.545,5.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.239,180.545,0.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.137,183.636,-2.737],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.573,186.192,-5.000],[0.00000000,0.75826278,-0.65194904,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[188.035,186.728,-5.000],[0.00000000,0.75778747,-0.65250145,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[184.985,189.871,-5.000],[0.00000000,0.75503702,-0.65568216,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.424,191.480,-5.000],[0.00000000,0.75503702,-0.65568216,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.246,195.786,-5.000],[0.00000000,0.74917251,-0.66237493,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.224,200.238,-5.000],[0.00000000,0.74324868,-0.66901525,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[175.021,200.463,-5.000],[0.00000000,0.74324868,-0.66901525,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[171.114,204.787,-5.000],[0.00000000,0.73679887,-0.67611199,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.376,209.257,-5.000],[0.00000000,0.73028130,-0.68314656,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[167.229,209.433,-5.000],[0.00000000,0.73028130,-0.68314656,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[163.638,213.728,-5.000],[0.00000000,0.72318348,-0.69065596,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.228,218.167,-5.000],[0.00000000,0.71600844,-0.69809162,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[160.094,218.341,-5.000],[0.00000000,0.71600844,-0.69809162,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[156.818,222.607,-5.000],[0.00000000,0.70819700,-0.70601488,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.734,227.014,-5.000],[0.00000000,0.70029788,-0.71385074,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[153.614,227.185,-5.000],[0.00000000,0.70029788,-0.71385074,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[150.650,231.422,-5.000],[0.00000000,0.69170636,-0.72217887,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.891,235.796,-5.000],[0.00000000,0.68301580,-0.73040360,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[147.469,236.465,-5.000],[0.00000000,0.68301580,-0.73040360,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[145.133,240.170,-5.000],[0.00000000,0.67839076,-0.73470128,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[144.744,240.822,-5.000],[0.00000000,0.67758646,-0.73544312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[142.891,243.932,-2.737],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.649,247.694,0.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[140.649,247.694,5.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.649,247.694,6.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.649,247.694,15.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_270()
    MoveL [[80.018,249.900,6.000],[0.00000000,0.23033025,-0.97311252,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.018,249.900,5.000],[0.00000000,0.23033025,-0.97311252,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.018,249.900,0.000],[0.00000000,0.23033025,-0.97311252,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[79.884,249.641,-0.182],[0.00000000,0.23033025,-0.97311252,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[79.751,249.383,-0.364],[0.00000000,0.23521129,-0.97194426,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[79.623,249.122,-0.546],[0.00000000,0.24008641,-0.97075152,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[78.960,247.771,-1.486],[0.00000000,0.24008641,-0.97075152,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[78.190,246.202,-2.578],[0.00000000,0.22810724,-0.97363601,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.344,244.673,-3.670],[0.00000000,0.21609343,-0.97637269,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[77.335,244.657,-3.682],[0.00000000,0.21609343,-0.97637269,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[76.498,243.144,-4.762],[0.00000000,0.20382077,-0.97900822,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[76.297,242.821,-5.000],[0.00000000,0.20111803,-0.97956702,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[75.586,241.675,-5.000],[0.00000000,0.19151600,-0.98148949,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[75.579,241.665,-5.000],[0.00000000,0.19151600,-0.98148949,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[74.674,240.206,-5.000],[0.00000000,0.17901118,-0.98384704,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[73.695,238.796,-5.000],[0.00000000,0.16647738,-0.98604527,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[73.691,238.791,-5.000],[0.00000000,0.16647738,-0.98604527,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[72.717,237.386,-5.000],[0.00000000,0.15380868,-0.98810065,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[71.671,236.033,-5.000],[0.00000000,0.14111465,-0.98999326,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[71.671,236.033,-5.000],[0.00000000,0.14111465,-0.98999326,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[70.626,234.680,-5.000],[0.00000000,0.12835527,-0.99172825,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[69.512,233.384,-5.000],[0.00000000,0.11557461,-0.99329880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[68.399,232.087,-5.000],[0.00000000,0.10280034,-0.99470201,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[67.221,230.849,-5.000],[0.00000000,0.09000909,-0.99594094,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[67.217,230.845,-5.000],[0.00000000,0.09000909,-0.99594094,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[66.035,229.604,-5.000],[0.00000000,0.07729570,-0.99700821,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[64.791,228.424,-5.000],[0.00000000,0.06456972,-0.99791320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[64.783,228.416,-5.000],[0.00000000,0.06456972,-0.99791320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[63.531,227.229,-5.000],[0.00000000,0.05199045,-0.99864758,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[62.221,226.106,-5.000],[0.00000000,0.03940293,-0.99922340,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[62.208,226.095,-5.000],[0.00000000,0.03940293,-0.99922340,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[60.885,224.962,-5.000],[0.00000000,0.02702617,-0.99963473,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[59.507,223.895,-5.000],[0.00000000,0.01464527,-0.99989275,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[59.490,223.881,-5.000],[0.00000000,0.01464527,-0.99989275,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[58.094,222.800,-5.000],[0.00000000,0.00253261,-0.99999679,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[56.648,221.788,-5.000],[0.00000000,0.00958041,0.99995411,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[56.625,221.772,-5.000],[0.00000000,0.00958041,0.99995411,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[55.156,220.744,-5.000],[0.00000000,0.01551645,0.99987961,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[54.524,220.324,-5.000],[0.00000000,0.01802907,0.99983746,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.663,219.751,-4.354],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[47.862,215.894,0.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[47.862,215.894,5.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.862,215.894,6.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.862,215.894,15.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_271()
    MoveL [[87.825,249.900,6.000],[0.00000000,0.25840639,-0.96603630,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.825,249.900,5.000],[0.00000000,0.25840639,-0.96603630,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.825,249.900,0.000],[0.00000000,0.25840639,-0.96603630,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[87.043,248.141,-1.203],[0.00000000,0.25840639,-0.96603630,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.261,246.382,-2.407],[0.00000000,0.24925417,-0.96843810,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.413,244.653,-3.610],[0.00000000,0.24007964,-0.97075320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[85.394,244.616,-3.635],[0.00000000,0.24007964,-0.97075320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[84.546,242.887,-4.839],[0.00000000,0.22810097,-0.97363748,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[84.421,242.662,-5.000],[0.00000000,0.22649756,-0.97401173,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[83.613,241.202,-5.000],[0.00000000,0.21608767,-0.97637396,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[83.606,241.189,-5.000],[0.00000000,0.21608767,-0.97637396,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[82.681,239.517,-5.000],[0.00000000,0.20381567,-0.97900928,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[81.673,237.895,-5.000],[0.00000000,0.19151155,-0.98149036,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[81.668,237.886,-5.000],[0.00000000,0.19151155,-0.98149036,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[80.665,236.272,-5.000],[0.00000000,0.17900752,-0.98384771,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[79.582,234.711,-5.000],[0.00000000,0.16647450,-0.98604576,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[79.579,234.706,-5.000],[0.00000000,0.16647450,-0.98604576,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[78.499,233.150,-5.000],[0.00000000,0.15380667,-0.98810096,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[77.341,231.651,-5.000],[0.00000000,0.14111351,-0.98999342,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[77.341,231.651,-5.000],[0.00000000,0.14111351,-0.98999342,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[76.183,230.152,-5.000],[0.00000000,0.12835505,-0.99172828,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[74.949,228.716,-5.000],[0.00000000,0.11557530,-0.99329872,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[73.716,227.279,-5.000],[0.00000000,0.10280193,-0.99470185,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[72.410,225.908,-5.000],[0.00000000,0.09001157,-0.99594072,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[72.407,225.905,-5.000],[0.00000000,0.09001157,-0.99594072,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[71.099,224.530,-5.000],[0.00000000,0.07729901,-0.99700796,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[69.722,223.224,-5.000],[0.00000000,0.06457387,-0.99791293,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[69.715,223.217,-5.000],[0.00000000,0.06457387,-0.99791293,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[68.331,221.905,-5.000],[0.00000000,0.05199532,-0.99864733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[66.883,220.664,-5.000],[0.00000000,0.03940852,-0.99922318,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[66.872,220.655,-5.000],[0.00000000,0.03940852,-0.99922318,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[65.413,219.404,-5.000],[0.00000000,0.02703233,-0.99963456,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[63.893,218.228,-5.000],[0.00000000,0.01465200,-0.99989265,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[63.878,218.216,-5.000],[0.00000000,0.01465200,-0.99989265,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[62.344,217.027,-5.000],[0.00000000,0.00253977,-0.99999677,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[60.754,215.915,-5.000],[0.00000000,0.00957284,0.99995418,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[60.735,215.901,-5.000],[0.00000000,0.00957284,0.99995418,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[59.125,214.775,-5.000],[0.00000000,0.01551267,0.99987967,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[57.489,213.687,-5.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[56.362,212.938,-5.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[49.700,208.508,0.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.700,208.508,5.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.700,208.508,6.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.700,208.508,15.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_272()
    MoveL [[95.558,249.900,6.000],[0.00000000,0.26831630,-0.96333087,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.558,249.900,5.000],[0.00000000,0.26831630,-0.96333087,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.558,249.900,0.000],[0.00000000,0.26831630,-0.96333087,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[95.014,248.606,-0.877],[0.00000000,0.26831630,-0.96333087,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[94.470,247.312,-1.755],[0.00000000,0.26584638,-0.96401541,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[93.913,246.023,-2.632],[0.00000000,0.26337472,-0.96469361,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[93.612,245.327,-3.106],[0.00000000,0.26337472,-0.96469361,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[92.771,243.381,-4.431],[0.00000000,0.25174259,-0.96779423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[92.370,242.564,-5.000],[0.00000000,0.24674204,-0.96908120,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[91.836,241.477,-5.000],[0.00000000,0.24007399,-0.97075459,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[91.829,241.462,-5.000],[0.00000000,0.24007399,-0.97075459,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[90.902,239.573,-5.000],[0.00000000,0.22809575,-0.97363871,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.883,237.732,-5.000],[0.00000000,0.21608289,-0.97637502,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[89.877,237.721,-5.000],[0.00000000,0.21608289,-0.97637502,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[88.864,235.891,-5.000],[0.00000000,0.20381144,-0.97901016,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.760,234.114,-5.000],[0.00000000,0.19150787,-0.98149108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[87.756,234.106,-5.000],[0.00000000,0.19150787,-0.98149108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[86.657,232.337,-5.000],[0.00000000,0.17900449,-0.98384826,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.470,230.625,-5.000],[0.00000000,0.16647213,-0.98604616,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[85.467,230.622,-5.000],[0.00000000,0.16647213,-0.98604616,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[84.282,228.914,-5.000],[0.00000000,0.15380502,-0.98810122,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.011,227.269,-5.000],[0.00000000,0.14111258,-0.98999356,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[83.011,227.269,-5.000],[0.00000000,0.14111258,-0.98999356,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[81.740,225.625,-5.000],[0.00000000,0.12835486,-0.99172830,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.386,224.048,-5.000],[0.00000000,0.11557587,-0.99329866,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.033,222.471,-5.000],[0.00000000,0.10280323,-0.99470171,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.600,220.966,-5.000],[0.00000000,0.09001362,-0.99594053,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[77.598,220.964,-5.000],[0.00000000,0.09001362,-0.99594053,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[76.162,219.456,-5.000],[0.00000000,0.07730174,-0.99700774,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.652,218.024,-5.000],[0.00000000,0.06457729,-0.99791271,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[74.646,218.018,-5.000],[0.00000000,0.06457729,-0.99791271,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[73.131,216.581,-5.000],[0.00000000,0.05199935,-0.99864712,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.544,215.221,-5.000],[0.00000000,0.03941315,-0.99922300,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[71.535,215.214,-5.000],[0.00000000,0.03941315,-0.99922300,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[69.940,213.847,-5.000],[0.00000000,0.02703746,-0.99963442,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.279,212.560,-5.000],[0.00000000,0.01465762,-0.99989257,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[68.267,212.551,-5.000],[0.00000000,0.01465762,-0.99989257,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[66.594,211.255,-5.000],[0.00000000,0.00254576,-0.99999676,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.860,210.042,-5.000],[0.00000000,0.00956648,0.99995424,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[64.844,210.030,-5.000],[0.00000000,0.00956648,0.99995424,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[63.094,208.806,-5.000],[0.00000000,0.01550949,0.99987972,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[62.462,208.386,-5.000],[0.00000000,0.01762121,0.99984473,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[61.315,207.623,-4.139],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[55.800,203.956,0.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[55.800,203.956,5.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.800,203.956,6.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.800,203.956,15.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_273()
    MoveL [[136.345,161.892,6.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.345,161.892,5.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.345,161.892,0.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[139.277,166.345,-3.332],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.744,168.574,-5.000],[0.00000000,0.18101639,-0.98348008,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[141.162,169.208,-5.000],[0.00000000,0.18175279,-0.98334425,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[143.008,172.096,-5.000],[0.00000000,0.18507730,-0.98272397,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.020,172.114,-5.000],[0.00000000,0.18507730,-0.98272397,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[144.854,174.984,-5.000],[0.00000000,0.19179134,-0.98143572,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.610,177.903,-5.000],[0.00000000,0.19849642,-0.98010161,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[146.620,177.919,-5.000],[0.00000000,0.19849642,-0.98010161,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[148.365,180.821,-5.000],[0.00000000,0.20528132,-0.97870301,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.029,183.771,-5.000],[0.00000000,0.21205638,-0.97725743,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[150.038,183.786,-5.000],[0.00000000,0.21205638,-0.97725743,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[151.694,186.720,-5.000],[0.00000000,0.21890130,-0.97574701,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.267,189.700,-5.000],[0.00000000,0.22573547,-0.97418864,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[153.274,189.713,-5.000],[0.00000000,0.22573547,-0.97418864,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[154.840,192.680,-5.000],[0.00000000,0.23262886,-0.97256558,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.322,195.690,-5.000],[0.00000000,0.23951059,-0.97089375,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[156.327,195.701,-5.000],[0.00000000,0.23951059,-0.97089375,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[157.803,198.701,-5.000],[0.00000000,0.24644030,-0.96915797,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.193,201.741,-5.000],[0.00000000,0.25335743,-0.96737274,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[159.197,201.750,-5.000],[0.00000000,0.25335743,-0.96737274,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[160.583,204.782,-5.000],[0.00000000,0.26031079,-0.96552488,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.881,207.852,-5.000],[0.00000000,0.26725067,-0.96362704,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[161.884,207.859,-5.000],[0.00000000,0.26725067,-0.96362704,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[163.180,210.922,-5.000],[0.00000000,0.27421465,-0.96166851,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.386,214.023,-5.000],[0.00000000,0.28116427,-0.95965965,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.592,217.123,-5.000],[0.00000000,0.28464414,-0.95863325,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[165.857,217.834,-5.000],[0.00000000,0.28543758,-0.95839730,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[166.754,220.240,-3.395],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.650,225.331,0.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[168.650,225.331,5.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.650,225.331,6.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.650,225.331,15.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_274()
    MoveL [[128.950,163.697,6.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.950,163.697,5.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.950,163.697,0.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.343,170.368,-4.992],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[133.350,170.379,-5.000],[0.00000000,0.17843837,-0.98395109,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[135.175,173.150,-5.000],[0.00000000,0.18175245,-0.98334432,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.969,175.956,-5.000],[0.00000000,0.18507661,-0.98272410,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[136.981,175.976,-5.000],[0.00000000,0.18507661,-0.98272410,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[138.763,178.762,-5.000],[0.00000000,0.19179067,-0.98143586,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.467,181.596,-5.000],[0.00000000,0.19849577,-0.98010174,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[140.478,181.614,-5.000],[0.00000000,0.19849577,-0.98010174,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[142.172,184.431,-5.000],[0.00000000,0.20528070,-0.97870314,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.787,187.293,-5.000],[0.00000000,0.21205578,-0.97725756,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.796,187.309,-5.000],[0.00000000,0.21205578,-0.97725756,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[145.402,190.155,-5.000],[0.00000000,0.21890074,-0.97574713,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.928,193.046,-5.000],[0.00000000,0.22573494,-0.97418876,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[146.935,193.060,-5.000],[0.00000000,0.22573494,-0.97418876,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[148.454,195.937,-5.000],[0.00000000,0.23262837,-0.97256570,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.891,198.855,-5.000],[0.00000000,0.23951013,-0.97089386,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[149.896,198.867,-5.000],[0.00000000,0.23951013,-0.97089386,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[151.327,201.774,-5.000],[0.00000000,0.24643988,-0.96915808,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.675,204.721,-5.000],[0.00000000,0.25335705,-0.96737284,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[152.679,204.730,-5.000],[0.00000000,0.25335705,-0.96737284,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[154.022,207.668,-5.000],[0.00000000,0.26031045,-0.96552497,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.280,210.643,-5.000],[0.00000000,0.26725038,-0.96362712,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[155.283,210.650,-5.000],[0.00000000,0.26725038,-0.96362712,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[156.538,213.618,-5.000],[0.00000000,0.27421440,-0.96166858,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.706,216.622,-5.000],[0.00000000,0.28116407,-0.95965971,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.875,219.625,-5.000],[0.00000000,0.28464404,-0.95863328,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.000,222.645,-5.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[160.033,222.735,-5.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[162.826,230.231,0.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[162.826,230.231,5.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.826,230.231,6.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.826,230.231,15.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_275()
    MoveL [[124.371,169.777,6.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[124.371,169.777,5.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[124.371,169.777,0.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.410,174.392,-3.454],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.771,176.458,-5.000],[0.00000000,0.18097151,-0.98348834,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[129.188,177.092,-5.000],[0.00000000,0.18175208,-0.98334439,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[130.930,179.816,-5.000],[0.00000000,0.18507587,-0.98272423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[130.943,179.837,-5.000],[0.00000000,0.18507587,-0.98272423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[132.671,182.540,-5.000],[0.00000000,0.19178996,-0.98143599,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.325,185.290,-5.000],[0.00000000,0.19849508,-0.98010188,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[134.336,185.309,-5.000],[0.00000000,0.19849508,-0.98010188,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[135.978,188.040,-5.000],[0.00000000,0.20528005,-0.97870328,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.545,190.815,-5.000],[0.00000000,0.21205515,-0.97725770,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[137.554,190.832,-5.000],[0.00000000,0.21205515,-0.97725770,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[139.111,193.591,-5.000],[0.00000000,0.21890014,-0.97574727,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.590,196.392,-5.000],[0.00000000,0.22573438,-0.97418889,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[140.597,196.406,-5.000],[0.00000000,0.22573438,-0.97418889,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[142.068,199.193,-5.000],[0.00000000,0.23262785,-0.97256583,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.460,202.020,-5.000],[0.00000000,0.23950965,-0.97089398,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.466,202.033,-5.000],[0.00000000,0.23950965,-0.97089398,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[144.851,204.848,-5.000],[0.00000000,0.24643943,-0.96915819,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.156,207.701,-5.000],[0.00000000,0.25335665,-0.96737294,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[146.160,207.711,-5.000],[0.00000000,0.25335665,-0.96737294,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[147.460,210.555,-5.000],[0.00000000,0.26031009,-0.96552507,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.678,213.434,-5.000],[0.00000000,0.26725006,-0.96362721,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[148.681,213.442,-5.000],[0.00000000,0.26725006,-0.96362721,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[149.896,216.314,-5.000],[0.00000000,0.27421413,-0.96166866,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.027,219.221,-5.000],[0.00000000,0.28116385,-0.95965978,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.158,222.127,-5.000],[0.00000000,0.28464393,-0.95863332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[152.423,222.838,-5.000],[0.00000000,0.28549029,-0.95838160,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[153.246,225.050,-3.525],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.215,230.335,0.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[155.215,230.335,5.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.215,230.335,6.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.215,230.335,15.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_276()
    MoveL [[196.234,249.900,6.000],[0.00000000,0.39826386,-0.91727090,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.234,249.900,5.000],[0.00000000,0.39826386,-0.91727090,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.234,249.900,0.000],[0.00000000,0.39826386,-0.91727090,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.193,249.571,-0.207],[0.00000000,0.39826386,-0.91727090,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[196.153,249.242,-0.414],[0.00000000,0.38280730,-0.92382821,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[196.091,248.917,-0.621],[0.00000000,0.36893823,-0.92945392,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[195.433,245.476,-2.811],[0.00000000,0.38652782,-0.92227775,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.774,242.036,-5.000],[0.00000000,0.40354814,-0.91495841,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[194.546,240.841,-5.000],[0.00000000,0.40933359,-0.91238480,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[193.419,234.948,-5.000],[0.00000000,0.43043217,-0.90262293,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.119,229.091,-5.000],[0.00000000,0.45087190,-0.89258867,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.615,226.819,-5.000],[0.00000000,0.46106852,-0.88736454,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.315,220.961,-5.000],[0.00000000,0.48006408,-0.87723342,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.839,215.146,-5.000],[0.00000000,0.49871074,-0.86676848,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.566,210.129,-5.000],[0.00000000,0.51984856,-0.85425844,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[187.467,209.739,-4.749],[0.00000000,0.52146757,-0.85327110,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[186.844,207.285,-3.166],[0.00000000,0.54352761,-0.83939129,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.361,204.798,-1.583],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.878,202.312,0.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.878,202.312,5.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.878,202.312,6.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.878,202.312,15.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_277()
    MoveL [[189.025,249.900,6.000],[0.00000000,0.39885485,-0.91701407,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.025,249.900,5.000],[0.00000000,0.39885485,-0.91701407,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.025,249.900,0.000],[0.00000000,0.39885485,-0.91701407,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.544,245.929,-2.500],[0.00000000,0.41910114,-0.90793955,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.063,241.958,-5.000],[0.00000000,0.43857084,-0.89869662,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[188.035,241.726,-5.000],[0.00000000,0.43968582,-0.89815165,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[187.313,235.770,-5.000],[0.00000000,0.46149538,-0.88714261,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.428,229.835,-5.000],[0.00000000,0.48236205,-0.87597195,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.114,227.729,-5.000],[0.00000000,0.49164721,-0.87079448,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.230,221.795,-5.000],[0.00000000,0.51086474,-0.85966110,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.173,215.889,-5.000],[0.00000000,0.52965948,-0.84821037,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.351,211.296,-5.000],[0.00000000,0.54854334,-0.83612212,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[183.031,209.507,-5.000],[0.00000000,0.55405950,-0.83247707,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[182.775,208.075,-4.091],[0.00000000,0.55843701,-0.82954693,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[182.151,204.862,-2.045],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.527,201.650,0.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.527,201.650,5.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.527,201.650,6.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.527,201.650,15.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_278()
    MoveL [[181.860,249.900,6.000],[0.00000000,0.43526380,-0.90030296,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.860,249.900,5.000],[0.00000000,0.43526380,-0.90030296,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.860,249.900,0.000],[0.00000000,0.43526380,-0.90030296,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.681,246.242,-2.289],[0.00000000,0.45357643,-0.89121738,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.501,242.584,-4.578],[0.00000000,0.47122845,-0.88201120,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[181.468,241.910,-5.000],[0.00000000,0.47374831,-0.88066029,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[181.207,236.591,-5.000],[0.00000000,0.49303661,-0.87000856,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.752,230.609,-5.000],[0.00000000,0.51381466,-0.85790122,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.600,228.611,-5.000],[0.00000000,0.52244735,-0.85267155,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.145,222.628,-5.000],[0.00000000,0.54166193,-0.84059643,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.521,216.660,-5.000],[0.00000000,0.56038283,-0.82823371,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.011,211.784,-5.000],[0.00000000,0.57987276,-0.81470705,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[178.969,211.384,-4.749],[0.00000000,0.58144728,-0.81358408,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[178.706,208.865,-3.166],[0.00000000,0.57345743,-0.81923536,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.223,206.379,-1.583],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.740,203.893,0.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[177.740,203.893,5.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[177.740,203.893,6.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[177.740,203.893,15.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_279()
    MoveL [[175.384,195.647,6.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.384,195.647,5.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.384,195.647,0.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[176.345,191.374,-2.737],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.140,187.842,-5.000],[0.00000000,0.54948138,-0.83550596,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[177.307,187.102,-5.000],[0.00000000,0.54957699,-0.83544308,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[178.279,182.831,-5.000],[0.00000000,0.55012852,-0.83508000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.575,172.752,-5.000],[0.00000000,0.55012852,-0.83508000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.907,166.902,-5.000],[0.00000000,0.55129651,-0.83430939,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.272,161.059,-5.000],[0.00000000,0.55246342,-0.83353714,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.076,153.337,-5.000],[0.00000000,0.55246342,-0.83353714,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.442,147.495,-5.000],[0.00000000,0.55372561,-0.83269919,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.842,141.660,-5.000],[0.00000000,0.55498653,-0.83185934,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.888,133.138,-5.000],[0.00000000,0.55498653,-0.83185934,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.910,128.879,-5.000],[0.00000000,0.55565633,-0.83141208,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.090,128.142,-5.000],[0.00000000,0.55577237,-0.83133451,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.946,124.624,-2.737],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.982,120.369,0.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.982,120.369,5.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.982,120.369,6.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.982,120.369,15.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_280()
    MoveL [[181.816,199.717,6.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.816,199.717,5.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.816,199.717,0.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.058,194.196,-3.537],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.572,191.912,-5.000],[0.00000000,0.54925347,-0.83565581,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.300,188.675,-5.000],[0.00000000,0.54957697,-0.83544309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.557,183.157,-5.000],[0.00000000,0.55012848,-0.83508003,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.560,174.363,-5.000],[0.00000000,0.55012848,-0.83508003,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.892,168.513,-5.000],[0.00000000,0.55129647,-0.83430942,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.257,162.670,-5.000],[0.00000000,0.55246337,-0.83353718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.052,154.989,-5.000],[0.00000000,0.55246337,-0.83353718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.417,149.146,-5.000],[0.00000000,0.55372555,-0.83269923,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.817,143.312,-5.000],[0.00000000,0.55498646,-0.83185938,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.554,136.078,-5.000],[0.00000000,0.55498646,-0.83185938,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.875,130.575,-5.000],[0.00000000,0.55565630,-0.83141210,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.660,127.351,-5.000],[0.00000000,0.55604889,-0.83114958,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.214,125.076,-3.537],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.552,119.578,0.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.552,119.578,5.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.552,119.578,6.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.552,119.578,15.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_281()
    MoveL [[189.371,198.794,6.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.371,198.794,5.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.371,198.794,0.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.332,194.521,-2.737],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.127,190.989,-5.000],[0.00000000,0.54948135,-0.83550598,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.293,190.248,-5.000],[0.00000000,0.54957695,-0.83544310,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[192.266,185.978,-5.000],[0.00000000,0.55012844,-0.83508005,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.544,175.974,-5.000],[0.00000000,0.55012844,-0.83508005,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.877,170.124,-5.000],[0.00000000,0.55129642,-0.83430945,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.242,164.281,-5.000],[0.00000000,0.55246332,-0.83353721,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.027,156.641,-5.000],[0.00000000,0.55246332,-0.83353721,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.392,150.798,-5.000],[0.00000000,0.55372550,-0.83269927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.793,144.964,-5.000],[0.00000000,0.55498640,-0.83185942,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.818,136.529,-5.000],[0.00000000,0.55498640,-0.83185942,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.840,132.271,-5.000],[0.00000000,0.55565627,-0.83141212,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[205.019,131.533,-5.000],[0.00000000,0.55577232,-0.83133455,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[205.876,128.015,-2.737],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.912,123.760,0.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.912,123.760,5.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.912,123.760,6.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.912,123.760,15.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_282()
    MoveL [[226.435,121.791,6.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.435,121.791,5.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.435,121.791,0.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[225.853,126.131,-2.737],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.371,129.720,-5.000],[0.00000000,0.51289312,-0.85845247,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[225.270,130.472,-5.000],[0.00000000,0.51313113,-0.85831022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[224.660,134.809,-5.000],[0.00000000,0.51450377,-0.85748812,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.610,149.381,-5.000],[0.00000000,0.51450377,-0.85748812,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.775,155.323,-5.000],[0.00000000,0.51736476,-0.85576498,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.859,161.253,-5.000],[0.00000000,0.52021998,-0.85403230,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.971,173.487,-5.000],[0.00000000,0.52021998,-0.85403230,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.056,179.417,-5.000],[0.00000000,0.52323905,-0.85218595,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.057,185.333,-5.000],[0.00000000,0.52625158,-0.85032892,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.845,198.436,-5.000],[0.00000000,0.52625158,-0.85032892,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.116,202.754,-5.000],[0.00000000,0.52782329,-0.84935421,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[213.984,203.502,-5.000],[0.00000000,0.52809549,-0.84918499,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[213.355,207.067,-2.737],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.594,211.380,0.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.594,211.380,5.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.594,211.380,6.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.594,211.380,15.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_283()
    MoveL [[233.880,120.207,6.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[233.880,120.207,5.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[233.880,120.207,0.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[233.127,125.816,-3.537],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.816,128.136,-5.000],[0.00000000,0.51232569,-0.85879123,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.375,131.425,-5.000],[0.00000000,0.51313121,-0.85831018,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.587,137.029,-5.000],[0.00000000,0.51450392,-0.85748803,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.702,150.427,-5.000],[0.00000000,0.51450392,-0.85748803,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.866,156.368,-5.000],[0.00000000,0.51736492,-0.85576489,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.951,162.298,-5.000],[0.00000000,0.52022015,-0.85403220,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.048,174.630,-5.000],[0.00000000,0.52022015,-0.85403220,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.133,180.560,-5.000],[0.00000000,0.52323924,-0.85218584,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.134,186.476,-5.000],[0.00000000,0.52625178,-0.85032880,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.117,198.420,-5.000],[0.00000000,0.52625178,-0.85032880,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.175,204.000,-5.000],[0.00000000,0.52782339,-0.84935415,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.598,207.268,-5.000],[0.00000000,0.52874408,-0.84878130,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.192,209.573,-3.537],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.208,215.146,0.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[219.208,215.146,5.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.208,215.146,6.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.208,215.146,15.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_284()
    MoveL [[240.644,123.697,6.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[240.644,123.697,5.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[240.644,123.697,0.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[240.062,128.037,-2.737],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.581,131.626,-5.000],[0.00000000,0.51289324,-0.85845240,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[239.480,132.378,-5.000],[0.00000000,0.51313128,-0.85831014,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[238.870,136.715,-5.000],[0.00000000,0.51450406,-0.85748794,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.794,151.472,-5.000],[0.00000000,0.51450406,-0.85748794,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.958,157.413,-5.000],[0.00000000,0.51736508,-0.85576479,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.043,163.343,-5.000],[0.00000000,0.52022032,-0.85403210,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.125,175.773,-5.000],[0.00000000,0.52022032,-0.85403210,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.209,181.703,-5.000],[0.00000000,0.52323943,-0.85218572,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.210,187.619,-5.000],[0.00000000,0.52625198,-0.85032867,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.963,200.927,-5.000],[0.00000000,0.52625198,-0.85032867,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.234,205.246,-5.000],[0.00000000,0.52782349,-0.84935408,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[228.102,205.993,-5.000],[0.00000000,0.52809566,-0.84918489,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[227.473,209.559,-2.737],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.712,213.871,0.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[226.712,213.871,5.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.712,213.871,6.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.712,213.871,15.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_285()
    MoveL [[249.900,165.847,6.000],[0.00000000,0.24068579,-0.97060309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,165.847,5.000],[0.00000000,0.24068579,-0.97060309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,165.847,0.000],[0.00000000,0.24068579,-0.97060309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.754,165.549,-0.208],[0.00000000,0.24068579,-0.97060309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.681,165.399,-0.312],[0.00000000,0.21917489,-0.97568559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.608,165.250,-0.415],[0.00000000,0.19755692,-0.98029142,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.510,165.116,-0.519],[0.00000000,0.17584242,-0.98441833,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.412,164.982,-0.623],[0.00000000,0.15404202,-0.98806430,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[248.564,163.824,-1.520],[0.00000000,0.15404202,-0.98806430,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[247.529,162.409,-2.616],[0.00000000,0.14132439,-0.98996334,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.422,161.049,-3.712],[0.00000000,0.12858340,-0.99169870,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[246.419,161.046,-3.714],[0.00000000,0.12858340,-0.99169870,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[245.315,159.689,-4.808],[0.00000000,0.11570681,-0.99328341,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[245.108,159.461,-5.000],[0.00000000,0.11344035,-0.99354481,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[244.141,158.391,-5.000],[0.00000000,0.10281075,-0.99470093,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[244.141,158.391,-5.000],[0.00000000,0.10281075,-0.99470093,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[242.968,157.093,-5.000],[0.00000000,0.08985132,-0.99595519,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[241.729,155.859,-5.000],[0.00000000,0.07687666,-0.99704061,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[240.490,154.624,-5.000],[0.00000000,0.06391302,-0.99795547,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[239.188,153.456,-5.000],[0.00000000,0.05093858,-0.99870179,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[239.186,153.454,-5.000],[0.00000000,0.05093858,-0.99870179,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[237.882,152.283,-5.000],[0.00000000,0.03804914,-0.99927587,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[236.520,151.182,-5.000],[0.00000000,0.02515336,-0.99968360,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[236.515,151.178,-5.000],[0.00000000,0.02515336,-0.99968360,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[235.149,150.073,-5.000],[0.00000000,0.01241365,-0.99992295,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[233.727,149.038,-5.000],[0.00000000,0.00032809,0.99999995,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[233.720,149.033,-5.000],[0.00000000,0.00032809,0.99999995,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[232.291,147.993,-5.000],[0.00000000,0.01284786,0.99991746,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[230.812,147.026,-5.000],[0.00000000,0.02536561,0.99967824,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[230.802,147.020,-5.000],[0.00000000,0.02536561,0.99967824,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[229.312,146.046,-5.000],[0.00000000,0.03760253,0.99929277,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[227.777,145.146,-5.000],[0.00000000,0.04983381,0.99875752,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[227.763,145.139,-5.000],[0.00000000,0.04983381,0.99875752,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[226.215,144.231,-5.000],[0.00000000,0.06173374,0.99809265,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[224.624,143.399,-5.000],[0.00000000,0.07362489,0.99728600,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[224.608,143.390,-5.000],[0.00000000,0.07362489,0.99728600,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[223.001,142.549,-5.000],[0.00000000,0.07943713,0.99683988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[222.320,142.212,-5.000],[0.00000000,0.08186855,0.99664314,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.375,141.745,-4.341],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,0.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,5.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,6.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,15.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_286()
    MoveL [[249.900,180.650,6.000],[0.00000000,0.26353600,-0.96464956,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,180.650,5.000],[0.00000000,0.26353600,-0.96464956,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,180.650,0.000],[0.00000000,0.26353600,-0.96464956,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.251,179.147,-1.024],[0.00000000,0.26353600,-0.96464956,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[248.605,177.651,-2.042],[0.00000000,0.24540549,-0.96942052,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[247.849,176.209,-3.060],[0.00000000,0.22718873,-0.97385075,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[247.839,176.190,-3.073],[0.00000000,0.22718873,-0.97385075,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[247.093,174.766,-4.078],[0.00000000,0.21534409,-0.97653823,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[246.345,173.493,-5.000],[0.00000000,0.20444214,-0.97887865,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[246.278,173.380,-5.000],[0.00000000,0.20346768,-0.97908166,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[246.269,173.365,-5.000],[0.00000000,0.20346768,-0.97908166,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[245.463,171.994,-5.000],[0.00000000,0.19127361,-0.98153676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[244.590,170.664,-5.000],[0.00000000,0.17904994,-0.98383999,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[244.583,170.653,-5.000],[0.00000000,0.17904994,-0.98383999,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[243.717,169.335,-5.000],[0.00000000,0.16656169,-0.98603104,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[242.786,168.062,-5.000],[0.00000000,0.15404667,-0.98806357,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[242.781,168.055,-5.000],[0.00000000,0.15404667,-0.98806357,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[241.854,166.789,-5.000],[0.00000000,0.14132823,-0.98996279,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[240.864,165.573,-5.000],[0.00000000,0.12858642,-0.99169831,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[240.861,165.569,-5.000],[0.00000000,0.12858642,-0.99169831,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[239.875,164.357,-5.000],[0.00000000,0.11570894,-0.99328316,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[238.826,163.197,-5.000],[0.00000000,0.10281198,-0.99470081,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[238.826,163.197,-5.000],[0.00000000,0.10281198,-0.99470081,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[237.778,162.038,-5.000],[0.00000000,0.08985162,-0.99595516,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[236.671,160.935,-5.000],[0.00000000,0.07687602,-0.99704066,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[235.564,159.832,-5.000],[0.00000000,0.06391146,-0.99795557,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[234.401,158.788,-5.000],[0.00000000,0.05093610,-0.99870191,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[234.398,158.786,-5.000],[0.00000000,0.05093610,-0.99870191,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[233.233,157.739,-5.000],[0.00000000,0.03804579,-0.99927600,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[232.015,156.754,-5.000],[0.00000000,0.02514916,-0.99968371,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[232.009,156.750,-5.000],[0.00000000,0.02514916,-0.99968371,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[230.785,155.760,-5.000],[0.00000000,0.01240869,-0.99992301,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[229.513,154.834,-5.000],[0.00000000,0.00033379,0.99999994,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[229.503,154.827,-5.000],[0.00000000,0.00033379,0.99999994,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[228.221,153.894,-5.000],[0.00000000,0.01285417,0.99991738,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[226.893,153.026,-5.000],[0.00000000,0.02537254,0.99967807,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[226.880,153.017,-5.000],[0.00000000,0.02537254,0.99967807,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[225.539,152.141,-5.000],[0.00000000,0.03760991,0.99929250,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[224.157,151.331,-5.000],[0.00000000,0.04984165,0.99875713,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[224.140,151.321,-5.000],[0.00000000,0.04984165,0.99875713,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[222.740,150.501,-5.000],[0.00000000,0.06174187,0.99809215,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[221.304,149.749,-5.000],[0.00000000,0.07363332,0.99728538,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[221.283,149.738,-5.000],[0.00000000,0.07363332,0.99728538,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[219.825,148.975,-5.000],[0.00000000,0.07944134,0.99683954,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[218.350,148.246,-5.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[216.850,147.505,-5.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,0.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,5.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,6.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,15.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_287()
    MoveL [[246.944,191.548,6.000],[0.00000000,0.26126897,-0.96526604,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.944,191.548,5.000],[0.00000000,0.26126897,-0.96526604,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.944,191.548,0.000],[0.00000000,0.26126897,-0.96526604,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[244.029,184.886,-4.545],[0.00000000,0.26126897,-0.96526604,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_43, tBrush \WObj:=wCanvas;
    MoveL [[243.737,184.219,-5.000],[0.00000000,0.25854570,-0.96599903,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[243.433,183.523,-5.000],[0.00000000,0.25570451,-0.96675499,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[242.806,182.175,-5.000],[0.00000000,0.25013157,-0.96821186,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[242.793,182.148,-5.000],[0.00000000,0.25013157,-0.96821186,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[242.178,180.827,-5.000],[0.00000000,0.23868165,-0.97109787,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[241.502,179.536,-5.000],[0.00000000,0.22719845,-0.97384848,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[241.490,179.513,-5.000],[0.00000000,0.22719845,-0.97384848,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[240.826,178.246,-5.000],[0.00000000,0.21535337,-0.97653619,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[240.100,177.012,-5.000],[0.00000000,0.20347653,-0.97907982,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[240.090,176.993,-5.000],[0.00000000,0.20347653,-0.97907982,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[239.375,175.777,-5.000],[0.00000000,0.19128181,-0.98153516,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[238.601,174.599,-5.000],[0.00000000,0.17905750,-0.98383861,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[238.592,174.585,-5.000],[0.00000000,0.17905750,-0.98383861,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[237.827,173.420,-5.000],[0.00000000,0.16656841,-0.98602990,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[237.004,172.295,-5.000],[0.00000000,0.15405254,-0.98806266,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[236.997,172.286,-5.000],[0.00000000,0.15405254,-0.98806266,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[236.180,171.170,-5.000],[0.00000000,0.14133308,-0.98996210,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[235.307,170.097,-5.000],[0.00000000,0.12859026,-0.99169781,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[235.303,170.092,-5.000],[0.00000000,0.12859026,-0.99169781,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[234.434,169.025,-5.000],[0.00000000,0.11571164,-0.99328285,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[233.511,168.003,-5.000],[0.00000000,0.10281354,-0.99470065,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[233.510,168.003,-5.000],[0.00000000,0.10281354,-0.99470065,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[232.587,166.982,-5.000],[0.00000000,0.08985199,-0.99595513,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[231.613,166.011,-5.000],[0.00000000,0.07687520,-0.99704072,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[230.638,165.040,-5.000],[0.00000000,0.06390947,-0.99795570,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[229.614,164.120,-5.000],[0.00000000,0.05093294,-0.99870208,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[229.611,164.117,-5.000],[0.00000000,0.05093294,-0.99870208,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[228.584,163.195,-5.000],[0.00000000,0.03804156,-0.99927616,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[227.510,162.327,-5.000],[0.00000000,0.02514384,-0.99968384,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[227.503,162.321,-5.000],[0.00000000,0.02514384,-0.99968384,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[226.422,161.447,-5.000],[0.00000000,0.01240245,-0.99992309,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[225.298,160.629,-5.000],[0.00000000,0.00034096,0.99999994,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[225.286,160.621,-5.000],[0.00000000,0.00034096,0.99999994,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[224.150,159.794,-5.000],[0.00000000,0.01286208,0.99991728,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[222.975,159.026,-5.000],[0.00000000,0.02538119,0.99967785,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[222.958,159.015,-5.000],[0.00000000,0.02538119,0.99967785,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[221.766,158.236,-5.000],[0.00000000,0.03761910,0.99929215,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[220.537,157.516,-5.000],[0.00000000,0.04985136,0.99875665,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[220.516,157.504,-5.000],[0.00000000,0.04985136,0.99875665,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[219.266,156.771,-5.000],[0.00000000,0.06175190,0.99809153,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[217.983,156.100,-5.000],[0.00000000,0.07364367,0.99728462,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[217.958,156.086,-5.000],[0.00000000,0.07364367,0.99728462,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[216.649,155.401,-5.000],[0.00000000,0.07944651,0.99683913,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.969,155.065,-5.000],[0.00000000,0.08242715,0.99659709,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.325,154.747,-4.551],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,0.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,5.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,6.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,15.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_288()
    MoveL [[221.581,141.426,6.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.581,141.426,5.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.581,141.426,0.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.149,145.785,-2.737],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.792,149.387,-5.000],[0.00000000,0.49678215,-0.86787527,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[220.717,150.143,-5.000],[0.00000000,0.49676679,-0.86788407,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[220.286,154.501,-5.000],[0.00000000,0.49667814,-0.86793481,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.842,158.997,-5.000],[0.00000000,0.49667814,-0.86793481,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.253,164.968,-5.000],[0.00000000,0.49648589,-0.86804479,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.668,170.939,-5.000],[0.00000000,0.49629363,-0.86815473,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.463,173.036,-5.000],[0.00000000,0.49629363,-0.86815473,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.879,179.007,-5.000],[0.00000000,0.49607847,-0.86827769,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.300,184.979,-5.000],[0.00000000,0.49586329,-0.86840060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[217.174,186.289,-5.000],[0.00000000,0.49586329,-0.86840060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[216.595,192.262,-5.000],[0.00000000,0.49562087,-0.86853898,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.023,198.234,-5.000],[0.00000000,0.49537841,-0.86867729,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[215.961,198.889,-5.000],[0.00000000,0.49537841,-0.86867729,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[215.401,204.731,-5.000],[0.00000000,0.49510318,-0.86883418,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.850,210.573,-5.000],[0.00000000,0.49482791,-0.86899099,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[214.813,210.966,-5.000],[0.00000000,0.49482791,-0.86899099,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[214.298,216.415,-5.000],[0.00000000,0.49451275,-0.86917037,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.791,221.865,-5.000],[0.00000000,0.49419753,-0.86934964,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[213.755,222.258,-5.000],[0.00000000,0.49419753,-0.86934964,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[213.284,227.315,-5.000],[0.00000000,0.49383306,-0.86955673,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.823,232.372,-5.000],[0.00000000,0.49346850,-0.86976367,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[212.759,233.069,-5.000],[0.00000000,0.49346850,-0.86976367,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[212.361,237.430,-5.000],[0.00000000,0.49326401,-0.86987965,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[212.293,238.186,-5.000],[0.00000000,0.49322857,-0.86989975,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[211.967,241.792,-2.737],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.573,246.153,0.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[211.573,246.153,5.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[211.573,246.153,6.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[211.573,246.153,15.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_289()
    MoveL [[228.967,139.587,6.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.967,139.587,5.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.967,139.587,0.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.408,145.218,-3.537],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.177,147.548,-5.000],[0.00000000,0.49681877,-0.86785431,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.850,150.850,-5.000],[0.00000000,0.49676679,-0.86788407,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.294,156.482,-5.000],[0.00000000,0.49667814,-0.86793480,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.976,159.698,-5.000],[0.00000000,0.49667814,-0.86793480,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.387,165.669,-5.000],[0.00000000,0.49648590,-0.86804479,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.802,171.640,-5.000],[0.00000000,0.49629363,-0.86815473,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.598,173.730,-5.000],[0.00000000,0.49629363,-0.86815473,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.013,179.702,-5.000],[0.00000000,0.49607848,-0.86827769,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.435,185.674,-5.000],[0.00000000,0.49586329,-0.86840060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[224.309,186.977,-5.000],[0.00000000,0.49586329,-0.86840060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[223.730,192.949,-5.000],[0.00000000,0.49562087,-0.86853898,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.159,198.921,-5.000],[0.00000000,0.49537841,-0.86867729,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[223.096,199.573,-5.000],[0.00000000,0.49537841,-0.86867729,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[222.537,205.409,-5.000],[0.00000000,0.49510319,-0.86883418,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.986,211.247,-5.000],[0.00000000,0.49482792,-0.86899098,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[221.949,211.641,-5.000],[0.00000000,0.49482792,-0.86899098,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[221.435,217.084,-5.000],[0.00000000,0.49451276,-0.86917037,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.929,222.528,-5.000],[0.00000000,0.49419754,-0.86934964,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[220.892,222.922,-5.000],[0.00000000,0.49419754,-0.86934964,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[220.422,227.973,-5.000],[0.00000000,0.49383308,-0.86955672,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.961,233.024,-5.000],[0.00000000,0.49346852,-0.86976366,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.500,238.075,-5.000],[0.00000000,0.49326402,-0.86987965,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.201,241.380,-5.000],[0.00000000,0.49313022,-0.86995551,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.044,243.127,-3.904],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.482,249.347,0.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[218.482,249.347,5.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[218.482,249.347,6.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[218.482,249.347,15.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_290()
    MoveL [[235.848,142.841,6.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.848,142.841,5.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.848,142.841,0.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.415,147.199,-2.737],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.058,150.802,-5.000],[0.00000000,0.49678215,-0.86787527,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[234.983,151.557,-5.000],[0.00000000,0.49676679,-0.86788407,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[234.553,155.916,-5.000],[0.00000000,0.49667814,-0.86793480,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.110,160.399,-5.000],[0.00000000,0.49667814,-0.86793480,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.520,166.370,-5.000],[0.00000000,0.49648590,-0.86804479,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.936,172.342,-5.000],[0.00000000,0.49629363,-0.86815473,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.732,174.425,-5.000],[0.00000000,0.49629363,-0.86815473,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.148,180.397,-5.000],[0.00000000,0.49607848,-0.86827769,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.569,186.369,-5.000],[0.00000000,0.49586330,-0.86840059,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[231.444,187.664,-5.000],[0.00000000,0.49586330,-0.86840059,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[230.866,193.636,-5.000],[0.00000000,0.49562088,-0.86853897,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.294,199.609,-5.000],[0.00000000,0.49537842,-0.86867728,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[230.232,200.256,-5.000],[0.00000000,0.49537842,-0.86867728,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[229.674,206.088,-5.000],[0.00000000,0.49510320,-0.86883417,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.123,211.921,-5.000],[0.00000000,0.49482793,-0.86899098,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[229.085,212.315,-5.000],[0.00000000,0.49482793,-0.86899098,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[228.572,217.753,-5.000],[0.00000000,0.49451277,-0.86917036,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.066,223.192,-5.000],[0.00000000,0.49419755,-0.86934963,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[228.029,223.587,-5.000],[0.00000000,0.49419755,-0.86934963,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[227.560,228.630,-5.000],[0.00000000,0.49383309,-0.86955671,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.100,233.675,-5.000],[0.00000000,0.49346854,-0.86976364,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[227.037,234.359,-5.000],[0.00000000,0.49346854,-0.86976364,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[226.639,238.720,-5.000],[0.00000000,0.49326403,-0.86987964,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[226.571,239.476,-5.000],[0.00000000,0.49322859,-0.86989974,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[226.245,243.082,-2.737],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.851,247.443,0.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[225.851,247.443,5.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.851,247.443,6.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.851,247.443,15.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_291()
    MoveL [[205.585,249.900,6.000],[0.00000000,0.57716116,-0.81663027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.585,249.900,5.000],[0.00000000,0.57716116,-0.81663027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.585,249.900,0.000],[0.00000000,0.57716116,-0.81663027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.184,247.887,-1.312],[0.00000000,0.57716116,-0.81663027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.784,245.875,-2.625],[0.00000000,0.57289317,-0.81963005,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.341,243.850,-3.937],[0.00000000,0.56860959,-0.82260752,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.792,242.211,-5.000],[0.00000000,0.56860959,-0.82260752,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[208.067,241.210,-5.000],[0.00000000,0.56860959,-0.82260752,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[209.351,236.545,-5.000],[0.00000000,0.56321825,-0.82630818,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.512,231.847,-5.000],[0.00000000,0.55780282,-0.82997350,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[210.575,231.593,-5.000],[0.00000000,0.55780282,-0.82997350,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[211.799,226.642,-5.000],[0.00000000,0.55292796,-0.83322906,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.907,221.664,-5.000],[0.00000000,0.54803410,-0.83645599,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[212.965,221.404,-5.000],[0.00000000,0.54803410,-0.83645599,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[214.130,216.165,-5.000],[0.00000000,0.54361062,-0.83933753,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.185,210.904,-5.000],[0.00000000,0.53917200,-0.84219567,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[215.238,210.639,-5.000],[0.00000000,0.53917200,-0.84219567,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[216.346,205.112,-5.000],[0.00000000,0.53514421,-0.84476072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.347,199.565,-5.000],[0.00000000,0.53110421,-0.84730651,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[217.396,199.296,-5.000],[0.00000000,0.53110421,-0.84730651,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[218.447,193.481,-5.000],[0.00000000,0.52742442,-0.84960195,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.396,187.648,-5.000],[0.00000000,0.52373471,-0.85188142,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.731,185.592,-5.000],[0.00000000,0.52373471,-0.85188142,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.434,181.269,-5.000],[0.00000000,0.52201091,-0.85293881,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[220.550,180.519,-5.000],[0.00000000,0.52171195,-0.85312171,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.103,176.941,-2.737],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.771,172.613,0.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.771,172.613,5.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.771,172.613,6.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.771,172.613,15.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_292()
    MoveL [[198.120,249.900,6.000],[0.00000000,0.57626158,-0.81726531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.120,249.900,5.000],[0.00000000,0.57626158,-0.81726531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.120,249.900,0.000],[0.00000000,0.57626158,-0.81726531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.010,246.888,-1.963],[0.00000000,0.57626158,-0.81726531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.900,243.875,-3.926],[0.00000000,0.57244016,-0.81994650,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.356,242.219,-5.000],[0.00000000,0.57034519,-0.82140512,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[200.733,240.846,-5.000],[0.00000000,0.56860627,-0.82260982,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[201.157,239.305,-5.000],[0.00000000,0.56860627,-0.82260982,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[202.415,234.736,-5.000],[0.00000000,0.56321536,-0.82631015,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.552,230.135,-5.000],[0.00000000,0.55780038,-0.82997514,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[203.618,229.871,-5.000],[0.00000000,0.55780038,-0.82997514,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[204.820,225.006,-5.000],[0.00000000,0.55292583,-0.83323047,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.909,220.114,-5.000],[0.00000000,0.54803229,-0.83645718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[205.968,219.845,-5.000],[0.00000000,0.54803229,-0.83645718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[207.117,214.684,-5.000],[0.00000000,0.54360904,-0.83933855,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.156,209.501,-5.000],[0.00000000,0.53917065,-0.84219654,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[208.210,209.228,-5.000],[0.00000000,0.53917065,-0.84219654,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[209.304,203.772,-5.000],[0.00000000,0.53514302,-0.84476148,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.293,198.296,-5.000],[0.00000000,0.53110319,-0.84730715,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[210.343,198.021,-5.000],[0.00000000,0.53110319,-0.84730715,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[211.381,192.269,-5.000],[0.00000000,0.52742352,-0.84960251,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.320,186.500,-5.000],[0.00000000,0.52373393,-0.85188190,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[212.441,185.761,-5.000],[0.00000000,0.52373393,-0.85188190,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[213.350,180.175,-5.000],[0.00000000,0.52201052,-0.85293905,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.857,176.896,-5.000],[0.00000000,0.52099899,-0.85355730,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.214,174.582,-3.537],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.078,168.989,0.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[215.078,168.989,5.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.078,168.989,6.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.078,168.989,15.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_293()
    MoveL [[190.656,249.900,6.000],[0.00000000,0.57580967,-0.81758377,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.656,249.900,5.000],[0.00000000,0.57580967,-0.81758377,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.656,249.900,0.000],[0.00000000,0.57580967,-0.81758377,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.836,245.888,-2.614],[0.00000000,0.57580967,-0.81758377,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.913,242.225,-5.000],[0.00000000,0.57252611,-0.81988649,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[193.016,241.875,-5.000],[0.00000000,0.57221176,-0.82010591,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[194.126,237.842,-5.000],[0.00000000,0.56860280,-0.82261222,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[194.247,237.401,-5.000],[0.00000000,0.56860280,-0.82261222,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[195.478,232.927,-5.000],[0.00000000,0.56321236,-0.82631219,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.592,228.422,-5.000],[0.00000000,0.55779785,-0.82997684,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[196.660,228.148,-5.000],[0.00000000,0.55779785,-0.82997684,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[197.841,223.369,-5.000],[0.00000000,0.55292364,-0.83323193,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.910,218.564,-5.000],[0.00000000,0.54803043,-0.83645839,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[198.972,218.286,-5.000],[0.00000000,0.54803043,-0.83645839,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[200.103,213.204,-5.000],[0.00000000,0.54360742,-0.83933961,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.126,208.098,-5.000],[0.00000000,0.53916926,-0.84219743,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[201.182,207.818,-5.000],[0.00000000,0.53916926,-0.84219743,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[202.262,202.432,-5.000],[0.00000000,0.53514180,-0.84476225,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.238,197.027,-5.000],[0.00000000,0.53110214,-0.84730781,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[203.289,196.745,-5.000],[0.00000000,0.53110214,-0.84730781,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[204.316,191.058,-5.000],[0.00000000,0.52742260,-0.84960309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.245,185.353,-5.000],[0.00000000,0.52373314,-0.85188239,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[205.562,183.403,-5.000],[0.00000000,0.52373314,-0.85188239,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[206.266,179.081,-5.000],[0.00000000,0.52201012,-0.85293929,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.382,178.331,-5.000],[0.00000000,0.52171129,-0.85312210,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.934,174.752,-2.737],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.603,170.424,0.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.603,170.424,5.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.603,170.424,6.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.603,170.424,15.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_294()
    MoveL [[118.200,119.393,6.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.200,119.393,5.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.200,119.393,0.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[117.500,115.070,-2.737],[0.00000000,0.38040294,-0.92482085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.920,111.496,-5.000],[0.00000000,0.37888151,-0.92544519,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[116.799,110.747,-5.000],[0.00000000,0.37856243,-0.92557576,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[116.064,106.429,-5.000],[0.00000000,0.37672043,-0.92632700,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[115.843,105.131,-5.000],[0.00000000,0.37672043,-0.92632700,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[114.995,100.148,-5.000],[0.00000000,0.37269129,-0.92795539,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.061,95.181,-5.000],[0.00000000,0.36865512,-0.92956624,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[114.001,94.866,-5.000],[0.00000000,0.36865512,-0.92956624,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[113.126,90.214,-5.000],[0.00000000,0.36408581,-0.93136541,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.159,85.580,-5.000],[0.00000000,0.35950772,-0.93314211,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[112.094,85.267,-5.000],[0.00000000,0.35950772,-0.93314211,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[111.193,80.946,-5.000],[0.00000000,0.35428686,-0.93513679,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.195,76.647,-5.000],[0.00000000,0.34905493,-0.93710227,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[110.123,76.335,-5.000],[0.00000000,0.34905493,-0.93710227,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[109.198,72.348,-5.000],[0.00000000,0.34304002,-0.93932079,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.171,68.386,-5.000],[0.00000000,0.33701102,-0.94150070,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[108.091,68.076,-5.000],[0.00000000,0.33701102,-0.94150070,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[107.144,64.423,-5.000],[0.00000000,0.33001766,-0.94397476,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.089,60.800,-5.000],[0.00000000,0.32300615,-0.94639687,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[106.000,60.493,-5.000],[0.00000000,0.32300615,-0.94639687,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[105.034,57.177,-5.000],[0.00000000,0.31479288,-0.94916039,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.955,53.897,-5.000],[0.00000000,0.30655597,-0.95185263,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[103.855,53.593,-5.000],[0.00000000,0.30655597,-0.95185263,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[102.875,50.617,-5.000],[0.00000000,0.29680315,-0.95493868,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.775,47.683,-5.000],[0.00000000,0.28701927,-0.95792481,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.674,44.749,-5.000],[0.00000000,0.28141671,-0.95958566,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[100.391,44.045,-5.000],[0.00000000,0.28005821,-0.95998302,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[99.505,41.841,-3.516],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.407,36.622,0.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[97.407,36.622,5.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.407,36.622,6.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.407,36.622,15.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
ENDMODULE
