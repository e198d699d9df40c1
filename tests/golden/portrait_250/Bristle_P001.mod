MODULE Bristle_P001
  ! bristle painting program Bristle: module 2 of 6: part 1, strokes 1..134; loaded and run by Bristle:main
  ! Strokes: examples/portrait_250.csv
  ! Stroke file sha256: 415164db453818e6fc917f6274a0d377d1f6570b28c970d0e521e266a6aebb26
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  PROC Part001()
    ! stroke 1: source stroke 210, grey10
    IF nLastStroke < 1 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[12.2073,56.8128,-20.8305,0.0000,54.0177,44.4693],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_1;
      nLastStroke := 1;
    ENDIF
    ! stroke 2: source stroke 210, grey10
    IF nLastStroke < 2 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[227.250,0.100,15.000],[0.00000000,0.87224196,0.48907460,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.5599,56.5279,-20.3203,0.0000,53.7924,43.0003],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_2;
      nLastStroke := 2;
    ENDIF
    ! stroke 3: source stroke 0, grey50
    IF nLastStroke < 3 THEN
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
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-0.8481,29.6534,25.4475,0.0000,34.8991,116.9954],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_3;
      nLastStroke := 3;
    ENDIF
    ! stroke 4: source stroke 0, grey50
    IF nLastStroke < 4 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.8744,30.4513,24.1827,0.0000,35.3661,118.7179],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_4;
      nLastStroke := 4;
    ENDIF
    ! stroke 5: source stroke 0, grey50
    IF nLastStroke < 5 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[1.8492,31.5991,22.3495,0.0000,36.0513,119.6926],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_5;
      nLastStroke := 5;
    ENDIF
    ! stroke 6: source stroke 0, grey50
    IF nLastStroke < 6 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[2.3490,32.9568,20.1616,0.0000,36.8815,120.1925],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_6;
      nLastStroke := 6;
    ENDIF
    ! stroke 7: source stroke 0, grey50
    IF nLastStroke < 7 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[2.3994,34.5176,17.6214,0.0000,37.8610,120.2428],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_7;
      nLastStroke := 7;
    ENDIF
    ! stroke 8: source stroke 0, grey50
    IF nLastStroke < 8 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[1.7976,36.3999,14.5242,0.0000,39.0759,119.6410],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_8;
      nLastStroke := 8;
    ENDIF
    ! stroke 9: source stroke 1, grey50
    IF nLastStroke < 9 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-12.4943,40.5198,7.6287,0.0000,41.8514,199.7615],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_9;
      nLastStroke := 9;
    ENDIF
    ! stroke 10: source stroke 1, grey50
    IF nLastStroke < 10 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-10.9164,40.9204,6.9505,0.0000,42.1291,201.3394],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_10;
      nLastStroke := 10;
    ENDIF
    ! stroke 11: source stroke 1, grey50
    IF nLastStroke < 11 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-9.6727,40.6228,7.4546,0.0000,41.9227,202.5832],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_11;
      nLastStroke := 11;
    ENDIF
    ! stroke 12: source stroke 1, grey50
    IF nLastStroke < 12 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-8.6176,39.8783,8.7122,0.0000,41.4094,203.6382],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_12;
      nLastStroke := 12;
    ENDIF
    ! stroke 13: source stroke 1, grey50
    IF nLastStroke < 13 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-7.7369,38.6839,10.7202,0.0000,40.5959,204.5189],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_13;
      nLastStroke := 13;
    ENDIF
    ! stroke 14: source stroke 1, grey50
    IF nLastStroke < 14 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-7.1333,36.7758,13.9016,0.0000,39.3227,205.1225],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_14;
      nLastStroke := 14;
    ENDIF
    ! stroke 15: source stroke 2, grey50
    IF nLastStroke < 15 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[10.1040,14.3881,47.8218,0.0000,27.7901,171.7567],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_15;
      nLastStroke := 15;
    ENDIF
    ! stroke 16: source stroke 2, grey50
    IF nLastStroke < 16 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[167.807,245.549,15.000],[0.00000000,0.81079461,-0.58533076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[9.5496,12.3755,50.4587,0.0000,27.1658,171.2023],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_16;
      nLastStroke := 16;
    ENDIF
    ! stroke 17: source stroke 2, grey50
    IF nLastStroke < 17 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[12.7901,12.1053,50.8062,0.0000,27.0885,174.0042],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_17;
      nLastStroke := 17;
    ENDIF
    ! stroke 18: source stroke 2, grey50
    IF nLastStroke < 18 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[206.931,249.900,15.000],[0.00000000,0.87248042,-0.48864907,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[18.1384,13.2597,49.3106,0.0000,27.4297,166.6421],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_18;
      nLastStroke := 18;
    ENDIF
    ! stroke 19: source stroke 2, grey50
    IF nLastStroke < 19 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[226.166,249.900,15.000],[0.00000000,0.83544081,-0.54958043,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[22.0234,14.3822,47.8296,0.0000,27.7882,178.6999],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_19;
      nLastStroke := 19;
    ENDIF
    ! stroke 20: source stroke 2, grey50
    IF nLastStroke < 20 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[241.125,249.900,15.000],[0.00000000,0.84529734,-0.53429618,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[24.9061,15.3843,46.4859,0.0000,28.1298,179.4985],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_20;
      nLastStroke := 20;
    ENDIF
    ! stroke 21: source stroke 3, grey70
    IF nLastStroke < 21 THEN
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
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[12.1100,19.6300,40.5784,0.0000,29.7916,164.1609],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_21;
      nLastStroke := 21;
    ENDIF
    ! stroke 22: source stroke 3, grey70
    IF nLastStroke < 22 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[14.2160,18.8174,41.7349,0.0000,29.4477,166.2669],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_22;
      nLastStroke := 22;
    ENDIF
    ! stroke 23: source stroke 3, grey70
    IF nLastStroke < 23 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[15.5206,17.7092,43.2927,0.0000,28.9981,167.5715],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_23;
      nLastStroke := 23;
    ENDIF
    ! stroke 24: source stroke 3, grey70
    IF nLastStroke < 24 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[16.3172,16.3817,45.1288,0.0000,28.4895,65.0659],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_24;
      nLastStroke := 24;
    ENDIF
    ! stroke 25: source stroke 3, grey70
    IF nLastStroke < 25 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[202.671,239.004,15.000],[0.00000000,0.93590188,0.35226080,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.5728,14.8075,47.2618,0.0000,27.9307,65.3215],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_25;
      nLastStroke := 25;
    ENDIF
    ! stroke 26: source stroke 3, grey70
    IF nLastStroke < 26 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[196.340,249.277,15.000],[0.00000000,0.93148903,0.36376942,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.8830,12.8311,49.8692,0.0000,27.2997,63.2192],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_26;
      nLastStroke := 26;
    ENDIF
    ! stroke 27: source stroke 4, grey30
    IF nLastStroke < 27 THEN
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
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-10.7129,34.0152,18.4420,0.0000,37.5429,-13.5695],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_27;
      nLastStroke := 27;
    ENDIF
    ! stroke 28: source stroke 4, grey30
    IF nLastStroke < 28 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-11.9580,33.9922,18.4793,0.0000,37.5284,-14.8145],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_28;
      nLastStroke := 28;
    ENDIF
    ! stroke 29: source stroke 4, grey30
    IF nLastStroke < 29 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-12.8587,34.4193,17.7821,0.0000,37.7986,-15.7153],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_29;
      nLastStroke := 29;
    ENDIF
    ! stroke 30: source stroke 4, grey30
    IF nLastStroke < 30 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-13.5274,35.1303,16.6171,0.0000,38.2526,-16.3839],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_30;
      nLastStroke := 30;
    ENDIF
    ! stroke 31: source stroke 4, grey30
    IF nLastStroke < 31 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-13.9632,36.1207,14.9858,0.0000,38.8935,-16.8197],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_31;
      nLastStroke := 31;
    ENDIF
    ! stroke 32: source stroke 4, grey30
    IF nLastStroke < 32 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-14.0501,37.5442,12.6244,0.0000,39.8314,-16.9066],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_32;
      nLastStroke := 32;
    ENDIF
    ! stroke 33: source stroke 6, grey50
    IF nLastStroke < 33 THEN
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
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[3.0661,51.3447,-11.1055,0.0000,49.7608,71.7642],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_33;
      nLastStroke := 33;
    ENDIF
    ! stroke 34: source stroke 6, grey50
    IF nLastStroke < 34 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[1.7604,52.3133,-12.8173,0.0000,50.5040,70.4585],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_34;
      nLastStroke := 34;
    ENDIF
    ! stroke 35: source stroke 6, grey50
    IF nLastStroke < 35 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.6529,52.3524,-12.8865,0.0000,50.5341,69.3510],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_35;
      nLastStroke := 35;
    ENDIF
    ! stroke 36: source stroke 6, grey50
    IF nLastStroke < 36 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-0.3478,51.7958,-11.9020,0.0000,50.1063,68.3503],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_36;
      nLastStroke := 36;
    ENDIF
    ! stroke 37: source stroke 6, grey50
    IF nLastStroke < 37 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-1.2582,50.6542,-9.8884,0.0000,49.2342,67.4399],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_37;
      nLastStroke := 37;
    ENDIF
    ! stroke 38: source stroke 6, grey50
    IF nLastStroke < 38 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-2.0363,48.6199,-6.3181,0.0000,47.6982,66.6619],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_38;
      nLastStroke := 38;
    ENDIF
    ! stroke 39: source stroke 7, grey50
    IF nLastStroke < 39 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[8.2086,27.8416,28.2897,0.0000,33.8687,78.2827],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_39;
      nLastStroke := 39;
    ENDIF
    ! stroke 40: source stroke 7, grey50
    IF nLastStroke < 40 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[7.4720,26.0423,31.0690,0.0000,32.8887,77.5461],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_40;
      nLastStroke := 40;
    ENDIF
    ! stroke 41: source stroke 7, grey50
    IF nLastStroke < 41 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[6.3273,24.9710,32.7021,0.0000,32.3269,76.4014],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_41;
      nLastStroke := 41;
    ENDIF
    ! stroke 42: source stroke 7, grey50
    IF nLastStroke < 42 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[4.9184,24.3853,33.5879,0.0000,32.0269,74.9925],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_42;
      nLastStroke := 42;
    ENDIF
    ! stroke 43: source stroke 7, grey50
    IF nLastStroke < 43 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[3.2752,24.3015,33.7141,0.0000,31.9844,73.3493],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_43;
      nLastStroke := 43;
    ENDIF
    ! stroke 44: source stroke 7, grey50
    IF nLastStroke < 44 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[1.3389,25.0053,32.6501,0.0000,32.3446,71.4130],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_44;
      nLastStroke := 44;
    ENDIF
    ! stroke 45: source stroke 5, grey50
    IF nLastStroke < 45 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-4.9816,54.6012,-16.8796,0.0000,52.2785,69.9846],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_45;
      nLastStroke := 45;
    ENDIF
    ! stroke 46: source stroke 5, grey50
    IF nLastStroke < 46 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-6.0853,54.8103,-17.2522,0.0000,52.4419,68.6450],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_46;
      nLastStroke := 46;
    ENDIF
    ! stroke 47: source stroke 5, grey50
    IF nLastStroke < 47 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-7.1845,55.0622,-17.7014,0.0000,52.6392,67.4606],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_47;
      nLastStroke := 47;
    ENDIF
    ! stroke 48: source stroke 5, grey50
    IF nLastStroke < 48 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-8.2757,55.3568,-18.2270,0.0000,52.8702,66.7420],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_48;
      nLastStroke := 48;
    ENDIF
    ! stroke 49: source stroke 5, grey50
    IF nLastStroke < 49 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-9.3583,55.6944,-18.8297,0.0000,53.1354,64.8132],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_49;
      nLastStroke := 49;
    ENDIF
    ! stroke 50: source stroke 5, grey50
    IF nLastStroke < 50 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-10.4342,56.0763,-19.5124,0.0000,53.4361,63.5750],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_50;
      nLastStroke := 50;
    ENDIF
    ! stroke 51: source stroke 8, grey30
    IF nLastStroke < 51 THEN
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
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-19.9137,28.4324,27.3676,0.0000,34.2000,164.3912],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_51;
      nLastStroke := 51;
    ENDIF
    ! stroke 52: source stroke 8, grey30
    IF nLastStroke < 52 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-20.5766,26.6074,30.2010,0.0000,33.1916,163.7283],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_52;
      nLastStroke := 52;
    ENDIF
    ! stroke 53: source stroke 8, grey30
    IF nLastStroke < 53 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-7.0395,34.8488,17.0791,0.0000,38.0722,180.4142],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_53;
      nLastStroke := 53;
    ENDIF
    ! stroke 54: source stroke 8, grey30
    IF nLastStroke < 54 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-20.4999,25.0859,32.5277,0.0000,32.3864,163.8049],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_54;
      nLastStroke := 54;
    ENDIF
    ! stroke 55: source stroke 8, grey30
    IF nLastStroke < 55 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-6.1729,33.7392,18.8915,0.0000,37.3693,181.2809],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_55;
      nLastStroke := 55;
    ENDIF
    ! stroke 56: source stroke 8, grey30
    IF nLastStroke < 56 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-19.9079,23.7570,34.5322,0.0000,31.7108,164.3969],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_56;
      nLastStroke := 56;
    ENDIF
    ! stroke 57: source stroke 8, grey30
    IF nLastStroke < 57 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-5.2760,32.6523,20.6542,0.0000,36.6935,182.1779],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_57;
      nLastStroke := 57;
    ENDIF
    ! stroke 58: source stroke 8, grey30
    IF nLastStroke < 58 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-18.7676,22.6346,36.2040,0.0000,31.1613,165.5373],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_58;
      nLastStroke := 58;
    ENDIF
    ! stroke 59: source stroke 8, grey30
    IF nLastStroke < 59 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-4.3477,31.5873,22.3685,0.0000,36.0442,183.1063],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_59;
      nLastStroke := 59;
    ENDIF
    ! stroke 60: source stroke 8, grey30
    IF nLastStroke < 60 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-16.7653,21.8729,37.3273,0.0000,30.7999,167.5395],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_60;
      nLastStroke := 60;
    ENDIF
    ! stroke 61: source stroke 12, grey10
    IF nLastStroke < 61 THEN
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
      MoveAbsJ [[4.6111,43.6214,2.3439,0.0000,44.0347,141.2459],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_61;
      nLastStroke := 61;
    ENDIF
    ! stroke 62: source stroke 12, grey10
    IF nLastStroke < 62 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[153.629,45.299,15.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.6027,45.2887,-0.5267,0.0000,45.2380,140.2375],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_62;
      nLastStroke := 62;
    ENDIF
    ! stroke 63: source stroke 12, grey10
    IF nLastStroke < 63 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[3.2416,46.9909,-3.4772,0.0000,46.4863,139.8764],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_63;
      nLastStroke := 63;
    ENDIF
    ! stroke 64: source stroke 12, grey10
    IF nLastStroke < 64 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[152.057,27.170,15.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.2751,48.7253,-6.5025,0.0000,47.7772,139.9100],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_64;
      nLastStroke := 64;
    ENDIF
    ! stroke 65: source stroke 12, grey10
    IF nLastStroke < 65 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[3.6814,50.4991,-9.6153,0.0000,49.1162,140.3163],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_65;
      nLastStroke := 65;
    ENDIF
    ! stroke 66: source stroke 12, grey10
    IF nLastStroke < 66 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[164.813,10.299,15.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[4.6480,52.3307,-12.8480,0.0000,50.5173,141.2829],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_66;
      nLastStroke := 66;
    ENDIF
    ! stroke 67: source stroke 95, grey10
    IF nLastStroke < 67 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[9.4156,45.8999,-1.5840,0.0000,45.6840,80.0131],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_67;
      nLastStroke := 67;
    ENDIF
    ! stroke 68: source stroke 95, grey10
    IF nLastStroke < 68 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[195.614,53.476,15.000],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[8.9864,44.6367,0.5982,0.0000,44.7651,79.5839],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_68;
      nLastStroke := 68;
    ENDIF
    ! stroke 69: source stroke 95, grey10
    IF nLastStroke < 69 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[188.257,55.429,15.000],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[8.0982,44.0826,1.5518,0.0000,44.3656,78.6957],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_69;
      nLastStroke := 69;
    ENDIF
    ! stroke 70: source stroke 9, grey10
    IF nLastStroke < 70 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-4.4970,43.6626,2.2731,0.0000,44.0642,142.3122],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_70;
      nLastStroke := 70;
    ENDIF
    ! stroke 71: source stroke 9, grey10
    IF nLastStroke < 71 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-5.5262,45.3035,-0.5523,0.0000,45.2488,141.2830],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_71;
      nLastStroke := 71;
    ENDIF
    ! stroke 72: source stroke 9, grey10
    IF nLastStroke < 72 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-5.9075,46.9958,-3.4857,0.0000,46.4899,140.9017],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_72;
      nLastStroke := 72;
    ENDIF
    ! stroke 73: source stroke 9, grey10
    IF nLastStroke < 73 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-5.8934,48.7310,-6.5126,0.0000,47.7815,140.9158],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_73;
      nLastStroke := 73;
    ENDIF
    ! stroke 74: source stroke 9, grey10
    IF nLastStroke < 74 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-5.5057,50.5168,-9.6464,0.0000,49.1296,141.3035],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_74;
      nLastStroke := 74;
    ENDIF
    ! stroke 75: source stroke 9, grey10
    IF nLastStroke < 75 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-4.5573,52.3784,-12.9325,0.0000,50.5541,142.2519],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_75;
      nLastStroke := 75;
    ENDIF
    ! stroke 76: source stroke 10, grey10
    IF nLastStroke < 76 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[14.5927,53.2752,-14.5220,0.0000,51.2468,220.5871],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_76;
      nLastStroke := 76;
    ENDIF
    ! stroke 77: source stroke 10, grey10
    IF nLastStroke < 77 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[14.0282,57.7189,-22.4556,0.0000,54.7367,220.5475],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_77;
      nLastStroke := 77;
    ENDIF
    ! stroke 78: source stroke 10, grey10
    IF nLastStroke < 78 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[9.1447,39.5677,9.2356,0.0000,41.1967,194.2484],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_78;
      nLastStroke := 78;
    ENDIF
    ! stroke 79: source stroke 10, grey10
    IF nLastStroke < 79 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[12.9612,57.1687,-21.4683,0.0000,54.2997,218.1350],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_79;
      nLastStroke := 79;
    ENDIF
    ! stroke 80: source stroke 10, grey10
    IF nLastStroke < 80 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[11.8746,56.6640,-20.5641,0.0000,53.9000,216.9199],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_80;
      nLastStroke := 80;
    ENDIF
    ! stroke 81: source stroke 10, grey10
    IF nLastStroke < 81 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[10.7758,56.2076,-19.7472,0.0000,53.5396,214.4262],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_81;
      nLastStroke := 81;
    ENDIF
    ! stroke 82: source stroke 10, grey10
    IF nLastStroke < 82 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[9.6536,55.7945,-19.0086,0.0000,53.2141,211.8920],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_82;
      nLastStroke := 82;
    ENDIF
    ! stroke 83: source stroke 13, grey50
    IF nLastStroke < 83 THEN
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
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-12.4252,29.5328,25.6380,0.0000,34.8292,192.5519],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_83;
      nLastStroke := 83;
    ENDIF
    ! stroke 84: source stroke 13, grey50
    IF nLastStroke < 84 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-10.5272,29.6651,25.4290,0.0000,34.9059,194.4499],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_84;
      nLastStroke := 84;
    ENDIF
    ! stroke 85: source stroke 13, grey50
    IF nLastStroke < 85 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-9.0921,29.2144,26.1400,0.0000,34.6456,195.8850],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_85;
      nLastStroke := 85;
    ENDIF
    ! stroke 86: source stroke 13, grey50
    IF nLastStroke < 86 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-7.9214,28.3833,27.4444,0.0000,34.1723,197.0557],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_86;
      nLastStroke := 86;
    ENDIF
    ! stroke 87: source stroke 13, grey50
    IF nLastStroke < 87 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-7.0021,27.1567,29.3529,0.0000,33.4904,197.9750],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_87;
      nLastStroke := 87;
    ENDIF
    ! stroke 88: source stroke 13, grey50
    IF nLastStroke < 88 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[86.925,165.586,15.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.4955,25.2832,32.2279,0.0000,32.4889,198.4816],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_88;
      nLastStroke := 88;
    ENDIF
    ! stroke 89: source stroke 11, grey50
    IF nLastStroke < 89 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[5.0469,11.8908,51.0810,0.0000,27.0282,177.5256],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_89;
      nLastStroke := 89;
    ENDIF
    ! stroke 90: source stroke 11, grey50
    IF nLastStroke < 90 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[139.077,249.900,15.000],[0.00000000,0.75019020,-0.66122210,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.2215,11.0664,52.1278,0.0000,26.8058,176.0078],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_90;
      nLastStroke := 90;
    ENDIF
    ! stroke 91: source stroke 11, grey50
    IF nLastStroke < 91 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[0.3648,10.9980,52.2141,0.0000,26.7880,173.7766],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_91;
      nLastStroke := 91;
    ENDIF
    ! stroke 92: source stroke 11, grey50
    IF nLastStroke < 92 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[114.312,249.900,15.000],[0.00000000,0.72926307,-0.68423342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.4471,11.0371,52.1648,0.0000,26.7981,173.9036],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_92;
      nLastStroke := 92;
    ENDIF
    ! stroke 93: source stroke 11, grey50
    IF nLastStroke < 93 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-5.0017,11.1645,52.0040,0.0000,26.8315,165.1629],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_93;
      nLastStroke := 93;
    ENDIF
    ! stroke 94: source stroke 11, grey50
    IF nLastStroke < 94 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[92.822,249.900,15.000],[0.00000000,0.77220466,-0.63537388,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.3314,11.3577,51.7596,0.0000,26.8827,161.5640],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_94;
      nLastStroke := 94;
    ENDIF
    ! stroke 95: source stroke 15, grey50
    IF nLastStroke < 95 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-1.8999,18.6928,41.9111,0.0000,29.3961,105.1558],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_95;
      nLastStroke := 95;
    ENDIF
    ! stroke 96: source stroke 15, grey50
    IF nLastStroke < 96 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-2.3640,16.9612,44.3314,0.0000,28.7074,104.6917],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_96;
      nLastStroke := 96;
    ENDIF
    ! stroke 97: source stroke 15, grey50
    IF nLastStroke < 97 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-3.6738,15.8417,45.8659,0.0000,28.2924,103.3819],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_97;
      nLastStroke := 97;
    ENDIF
    ! stroke 98: source stroke 15, grey50
    IF nLastStroke < 98 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-5.8356,15.3953,46.4711,0.0000,28.1336,101.2200],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_98;
      nLastStroke := 98;
    ENDIF
    ! stroke 99: source stroke 14, grey50
    IF nLastStroke < 99 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-3.7298,51.5772,-11.5159,0.0000,49.9387,72.6478],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_99;
      nLastStroke := 99;
    ENDIF
    ! stroke 100: source stroke 14, grey50
    IF nLastStroke < 100 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-3.6919,53.3744,-14.6980,0.0000,51.3237,72.6858],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_100;
      nLastStroke := 100;
    ENDIF
    ! stroke 101: source stroke 14, grey50
    IF nLastStroke < 101 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-3.1944,54.3533,-16.4382,0.0000,52.0849,73.4422],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_101;
      nLastStroke := 101;
    ENDIF
    ! stroke 102: source stroke 14, grey50
    IF nLastStroke < 102 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-2.0855,54.2546,-16.2625,0.0000,52.0080,74.7533],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_102;
      nLastStroke := 102;
    ENDIF
    ! stroke 103: source stroke 14, grey50
    IF nLastStroke < 103 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-0.9749,54.1975,-16.1609,0.0000,51.9635,77.5008],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_103;
      nLastStroke := 103;
    ENDIF
    ! stroke 104: source stroke 14, grey50
    IF nLastStroke < 104 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.1679,54.1820,-16.1334,0.0000,51.9514,88.0357],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_104;
      nLastStroke := 104;
    ENDIF
    ! stroke 105: source stroke 18, grey10
    IF nLastStroke < 105 THEN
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
      MoveAbsJ [[6.9711,32.5216,20.8653,0.0000,36.6131,79.8178],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_105;
      nLastStroke := 105;
    ENDIF
    ! stroke 106: source stroke 18, grey10
    IF nLastStroke < 106 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[167.750,116.116,15.000],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.3544,33.3066,19.5947,0.0000,37.0988,79.2011],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_106;
      nLastStroke := 106;
    ENDIF
    ! stroke 107: source stroke 18, grey10
    IF nLastStroke < 107 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[167.383,110.657,15.000],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.2127,34.1920,18.1534,0.0000,37.6546,79.0594],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_107;
      nLastStroke := 107;
    ENDIF
    ! stroke 108: source stroke 18, grey10
    IF nLastStroke < 108 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[6.5273,35.1762,16.5418,0.0000,38.2820,121.3706],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_108;
      nLastStroke := 108;
    ENDIF
    ! stroke 109: source stroke 21, grey10
    IF nLastStroke < 109 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[242.019,52.945,15.000],[0.00000000,0.75313333,-0.65786791,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.6684,46.5101,-2.6418,0.0000,46.1317,186.9433],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_109;
      nLastStroke := 109;
    ENDIF
    ! stroke 110: source stroke 21, grey10
    IF nLastStroke < 110 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[14.7858,44.5065,0.8225,0.0000,44.6711,302.5484],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_110;
      nLastStroke := 110;
    ENDIF
    ! stroke 111: source stroke 21, grey10
    IF nLastStroke < 111 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[14.2723,42.9773,3.4474,0.0000,43.5753,302.0349],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_111;
      nLastStroke := 111;
    ENDIF
    ! stroke 112: source stroke 21, grey10
    IF nLastStroke < 112 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[13.1000,41.9147,5.2613,0.0000,42.8240,300.8626],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_112;
      nLastStroke := 112;
    ENDIF
    ! stroke 113: source stroke 17, grey10
    IF nLastStroke < 113 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[128.468,0.100,15.000],[0.00000000,0.03824854,0.99926826,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.3975,54.1842,-16.1373,0.0000,51.9531,274.7815],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_113;
      nLastStroke := 113;
    ENDIF
    ! stroke 114: source stroke 17, grey10
    IF nLastStroke < 114 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[1.7232,54.2314,-16.2213,0.0000,51.9899,276.7886],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_114;
      nLastStroke := 114;
    ENDIF
    ! stroke 115: source stroke 17, grey10
    IF nLastStroke < 115 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[151.493,0.100,15.000],[0.00000000,0.00907477,0.99995882,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.0336,54.3364,-16.4081,0.0000,52.0717,274.0736],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_115;
      nLastStroke := 115;
    ENDIF
    ! stroke 116: source stroke 17, grey10
    IF nLastStroke < 116 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[4.2759,54.4900,-16.6817,0.0000,52.1917,274.8426],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_116;
      nLastStroke := 116;
    ENDIF
    ! stroke 117: source stroke 16, grey30
    IF nLastStroke < 117 THEN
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
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-3.4489,37.4487,12.7835,0.0000,39.7678,227.9729],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_117;
      nLastStroke := 117;
    ENDIF
    ! stroke 118: source stroke 16, grey30
    IF nLastStroke < 118 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-4.5817,38.6418,10.7907,0.0000,40.5675,226.8401],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_118;
      nLastStroke := 118;
    ENDIF
    ! stroke 119: source stroke 16, grey30
    IF nLastStroke < 119 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-5.8308,38.9610,10.2555,0.0000,40.7835,225.5910],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_119;
      nLastStroke := 119;
    ENDIF
    ! stroke 120: source stroke 16, grey30
    IF nLastStroke < 120 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-7.2412,38.4099,11.1791,0.0000,40.4110,224.1806],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_120;
      nLastStroke := 120;
    ENDIF
    ! stroke 121: source stroke 25, grey50
    IF nLastStroke < 121 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-16.4914,26.8802,29.7803,0.0000,33.3395,233.6046],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_121;
      nLastStroke := 121;
    ENDIF
    ! stroke 122: source stroke 25, grey50
    IF nLastStroke < 122 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-14.9925,25.9218,31.2534,0.0000,32.8247,235.1035],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_122;
      nLastStroke := 122;
    ENDIF
    ! stroke 123: source stroke 25, grey50
    IF nLastStroke < 123 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-13.4237,25.8734,31.3275,0.0000,32.7990,236.6722],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_123;
      nLastStroke := 123;
    ENDIF
    ! stroke 124: source stroke 25, grey50
    IF nLastStroke < 124 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-11.8612,26.7372,30.0009,0.0000,33.2619,238.2347],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_124;
      nLastStroke := 124;
    ENDIF
    ! stroke 125: source stroke 19, grey50
    IF nLastStroke < 125 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-6.1340,27.4957,28.8275,0.0000,33.6768,115.4595],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_125;
      nLastStroke := 125;
    ENDIF
    ! stroke 126: source stroke 19, grey50
    IF nLastStroke < 126 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-7.7218,26.7175,30.0312,0.0000,33.2512,113.8717],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_126;
      nLastStroke := 126;
    ENDIF
    ! stroke 127: source stroke 19, grey50
    IF nLastStroke < 127 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-8.6033,25.4824,31.9247,0.0000,32.5930,112.9902],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_127;
      nLastStroke := 127;
    ENDIF
    ! stroke 128: source stroke 19, grey50
    IF nLastStroke < 128 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-8.7525,23.7565,34.5329,0.0000,31.7106,112.8410],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_128;
      nLastStroke := 128;
    ENDIF
    ! stroke 129: source stroke 20, grey70
    IF nLastStroke < 129 THEN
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
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[5.6276,11.2092,51.9476,0.0000,26.8432,225.6490],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_129;
      nLastStroke := 129;
    ENDIF
    ! stroke 130: source stroke 20, grey70
    IF nLastStroke < 130 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[7.8365,11.4094,51.6941,0.0000,26.8965,227.7266],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_130;
      nLastStroke := 130;
    ENDIF
    ! stroke 131: source stroke 20, grey70
    IF nLastStroke < 131 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[10.0222,11.6738,51.3580,0.0000,26.9682,229.3897],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_131;
      nLastStroke := 131;
    ENDIF
    ! stroke 132: source stroke 20, grey70
    IF nLastStroke < 132 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[12.1794,12.0007,50.9404,0.0000,27.0590,232.0480],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_132;
      nLastStroke := 132;
    ENDIF
    ! stroke 133: source stroke 26, grey50
    IF nLastStroke < 133 THEN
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
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[15.3939,33.4580,19.3489,0.0000,37.1932,141.5415],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_133;
      nLastStroke := 133;
    ENDIF
    ! stroke 134: source stroke 26, grey50
    IF nLastStroke < 134 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[16.0611,31.8515,21.9445,0.0000,36.2040,142.2086],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_134;
      nLastStroke := 134;
    ENDIF
  ENDPROC
  PROC Stroke_1()
    MoveL [[233.149,0.100,6.000],[0.00000000,0.87572582,0.48280876,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[233.149,0.100,5.000],[0.00000000,0.87572582,0.48280876,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[233.149,0.100,0.000],[0.00000000,0.87572582,0.48280876,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[233.166,0.318,-0.137],[0.00000000,0.87499002,0.48414096,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[233.722,8.079,-5.000],[0.00000000,0.87767348,0.47925907,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.986,11.760,-5.000],[0.00000000,0.87893661,0.47693861,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.957,20.523,-5.000],[0.00000000,0.88459498,0.46636008,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.195,22.665,-3.653],[0.00000000,0.88595872,0.46376411,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.960,28.459,0.000],[0.00000000,0.88835580,0.45915572,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.960,28.459,5.000],[0.00000000,0.88835580,0.45915572,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.960,28.459,6.000],[0.00000000,0.88835580,0.45915572,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.960,28.459,15.000],[0.00000000,0.88835580,0.45915572,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_2()
    MoveL [[227.250,0.100,6.000],[0.00000000,0.87224196,0.48907460,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.250,0.100,5.000],[0.00000000,0.87224196,0.48907460,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.250,0.100,0.000],[0.00000000,0.87224196,0.48907460,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[227.284,0.632,-0.333],[0.00000000,0.87324986,0.48727270,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[227.817,8.080,-5.000],[0.00000000,0.87689739,0.48067761,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.119,12.293,-5.000],[0.00000000,0.87893865,0.47693484,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.117,21.294,-5.000],[0.00000000,0.88462548,0.46630222,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.355,23.435,-3.653],[0.00000000,0.88595983,0.46376199,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.120,29.230,0.000],[0.00000000,0.88835580,0.45915572,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[230.120,29.230,5.000],[0.00000000,0.88835580,0.45915572,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.120,29.230,6.000],[0.00000000,0.88835580,0.45915572,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.120,29.230,15.000],[0.00000000,0.88835580,0.45915572,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_3()
    MoveL [[119.616,136.262,6.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.616,136.262,5.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.616,136.262,0.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[112.296,133.032,-5.000],[0.00000000,0.97008855,-0.24275133,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.132,129.871,-5.000],[0.00000000,0.96955846,-0.24485995,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.384,122.831,-5.000],[0.00000000,0.96631760,-0.25735249,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.991,116.206,-5.000],[0.00000000,0.96189694,-0.27341228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.949,110.000,-5.000],[0.00000000,0.95741805,-0.28870519,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.259,104.216,-5.000],[0.00000000,0.95291044,-0.30325185,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.920,98.855,-5.000],[0.00000000,0.94852415,-0.31670481,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.864,97.102,-5.000],[0.00000000,0.94750758,-0.31973332,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,95.173,0.000],[0.00000000,0.94637778,-0.32306207,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,95.173,5.000],[0.00000000,0.94637778,-0.32306207,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,95.173,6.000],[0.00000000,0.94637778,-0.32306207,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,95.173,15.000],[0.00000000,0.94637778,-0.32306207,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_4()
    MoveL [[130.627,131.325,6.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.627,131.325,5.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.627,131.325,0.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[123.308,128.096,-5.000],[0.00000000,0.97027057,-0.24202277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.749,121.673,-5.000],[0.00000000,0.96955866,-0.24485916,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.714,114.512,-5.000],[0.00000000,0.96631800,-0.25735099,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.042,107.781,-5.000],[0.00000000,0.96189733,-0.27341091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.730,101.482,-5.000],[0.00000000,0.95741842,-0.28870394,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.779,95.616,-5.000],[0.00000000,0.95291080,-0.30325072,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.189,90.186,-5.000],[0.00000000,0.94850799,-0.31675320,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.864,87.871,-5.000],[0.00000000,0.94733282,-0.32025072,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,85.944,0.000],[0.00000000,0.94634445,-0.32315969,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,85.944,5.000],[0.00000000,0.94634445,-0.32315969,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,85.944,6.000],[0.00000000,0.94634445,-0.32315969,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,85.944,15.000],[0.00000000,0.94634445,-0.32315969,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_5()
    MoveL [[137.127,124.399,6.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.127,124.399,5.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.127,124.399,0.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[129.807,121.169,-5.000],[0.00000000,0.97031203,-0.24185648,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.366,113.474,-5.000],[0.00000000,0.96955885,-0.24485840,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.044,106.192,-5.000],[0.00000000,0.96631838,-0.25734953,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.093,99.355,-5.000],[0.00000000,0.96189771,-0.27340957,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.511,92.963,-5.000],[0.00000000,0.95741879,-0.28870272,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.300,87.017,-5.000],[0.00000000,0.95291115,-0.30324963,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.458,81.517,-5.000],[0.00000000,0.94849569,-0.31679003,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.865,78.641,-5.000],[0.00000000,0.94719734,-0.32065122,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,76.715,0.000],[0.00000000,0.94631899,-0.32323423,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,76.715,5.000],[0.00000000,0.94631899,-0.32323423,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,76.715,6.000],[0.00000000,0.94631899,-0.32323423,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,76.715,15.000],[0.00000000,0.94631899,-0.32323423,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_6()
    MoveL [[140.744,116.200,6.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.744,116.200,5.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.744,116.200,0.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.425,112.971,-5.000],[0.00000000,0.97031209,-0.24185627,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.984,105.276,-5.000],[0.00000000,0.96955903,-0.24485767,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.374,97.873,-5.000],[0.00000000,0.96631876,-0.25734812,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.144,90.930,-5.000],[0.00000000,0.96189808,-0.27340828,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.292,84.445,-5.000],[0.00000000,0.95741914,-0.28870154,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.820,78.418,-5.000],[0.00000000,0.95291149,-0.30324856,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.727,72.848,-5.000],[0.00000000,0.94840081,-0.31707396,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.865,69.427,-5.000],[0.00000000,0.94743395,-0.31995143,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[1.014,67.736,-0.590],[0.00000000,0.94695293,-0.32137229,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[0.100,67.500,0.000],[0.00000000,0.94777467,-0.31894071,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,67.500,5.000],[0.00000000,0.94777467,-0.31894071,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,67.500,6.000],[0.00000000,0.94777467,-0.31894071,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,67.500,15.000],[0.00000000,0.94777467,-0.31894071,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_7()
    MoveL [[141.479,106.730,6.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.479,106.730,5.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.479,106.730,0.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[134.159,103.501,-5.000],[0.00000000,0.97027075,-0.24202204,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.601,97.077,-5.000],[0.00000000,0.96955921,-0.24485696,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.704,89.554,-5.000],[0.00000000,0.96631912,-0.25734675,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.195,82.504,-5.000],[0.00000000,0.96189844,-0.27340702,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.073,75.926,-5.000],[0.00000000,0.95741949,-0.28870040,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.341,69.819,-5.000],[0.00000000,0.95291182,-0.30324752,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.997,64.180,-5.000],[0.00000000,0.94840113,-0.31707303,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.871,60.199,-5.000],[0.00000000,0.94626679,-0.32338700,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.042,59.007,-1.891],[0.00000000,0.94561938,-0.32527526,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,58.301,0.000],[0.00000000,0.94511120,-0.32674886,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,58.301,5.000],[0.00000000,0.94511120,-0.32674886,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,58.301,6.000],[0.00000000,0.94511120,-0.32674886,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,58.301,15.000],[0.00000000,0.94511120,-0.32674886,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_8()
    MoveL [[137.702,95.269,6.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.702,95.269,5.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.702,95.269,0.000],[0.00000000,0.97062534,-0.24059601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.383,92.040,-5.000],[0.00000000,0.97008901,-0.24274947,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.218,88.879,-5.000],[0.00000000,0.96955939,-0.24485627,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.034,81.235,-5.000],[0.00000000,0.96631948,-0.25734543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.246,74.079,-5.000],[0.00000000,0.96189878,-0.27340580,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.855,67.408,-5.000],[0.00000000,0.95741983,-0.28869928,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.861,61.220,-5.000],[0.00000000,0.95291214,-0.30324651,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.266,55.511,-5.000],[0.00000000,0.94840143,-0.31707212,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.878,50.972,-5.000],[0.00000000,0.94577761,-0.32481488,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.070,50.279,-3.192],[0.00000000,0.94537131,-0.32599552,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,49.101,0.000],[0.00000000,0.94461198,-0.32818927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,49.101,5.000],[0.00000000,0.94461198,-0.32818927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,49.101,6.000],[0.00000000,0.94461198,-0.32818927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,49.101,15.000],[0.00000000,0.94461198,-0.32818927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_9()
    MoveL [[32.176,81.103,6.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.176,81.103,5.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.176,81.103,0.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.519,88.649,-5.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[28.911,90.376,-5.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[26.919,96.036,-5.000],[0.00000000,0.46812195,-0.88366387,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.310,101.816,-5.000],[0.00000000,0.46385054,-0.88591347,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.970,110.219,-5.000],[0.00000000,0.47210921,-0.88154007,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.308,125.060,-5.000],[0.00000000,0.48333888,-0.87543334,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.922,140.569,-5.000],[0.00000000,0.49436114,-0.86925661,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.804,156.753,-5.000],[0.00000000,0.50527431,-0.86295879,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.948,173.621,-5.000],[0.00000000,0.51613549,-0.85650695,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.347,191.181,-5.000],[0.00000000,0.52697715,-0.84987945,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.997,209.437,-5.000],[0.00000000,0.53781680,-0.84306174,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.895,228.397,-5.000],[0.00000000,0.54866287,-0.83604369,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[1.616,241.943,-5.000],[0.00000000,0.56343860,-0.82615794,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[1.039,248.064,-1.157],[0.00000000,0.56999831,-0.82164586,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.799,249.900,0.000],[0.00000000,0.57730786,-0.81652657,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.799,249.900,5.000],[0.00000000,0.57730786,-0.81652657,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.799,249.900,6.000],[0.00000000,0.57730786,-0.81652657,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.799,249.900,15.000],[0.00000000,0.57730786,-0.81652657,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_10()
    MoveL [[43.312,76.456,6.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.312,76.456,5.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.312,76.456,0.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[40.656,84.002,-5.000],[0.00000000,0.47936900,-0.87761345,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.371,99.011,-5.000],[0.00000000,0.47241115,-0.88137830,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.234,112.826,-5.000],[0.00000000,0.48051856,-0.87698456,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.363,127.337,-5.000],[0.00000000,0.49141774,-0.87092399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.750,142.551,-5.000],[0.00000000,0.50211572,-0.86480044,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.392,158.472,-5.000],[0.00000000,0.51271321,-0.85855994,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.283,175.105,-5.000],[0.00000000,0.52326895,-0.85216760,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.421,192.455,-5.000],[0.00000000,0.53381644,-0.84560039,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.804,210.525,-5.000],[0.00000000,0.54437376,-0.83884278,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.428,229.318,-5.000],[0.00000000,0.55494953,-0.83188401,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.047,241.951,-5.000],[0.00000000,0.56737504,-0.82345951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.293,248.838,-0.670],[0.00000000,0.57402929,-0.81883477,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[7.149,249.900,0.000],[0.00000000,0.57927963,-0.81512889,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[7.149,249.900,5.000],[0.00000000,0.57927963,-0.81512889,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[7.149,249.900,6.000],[0.00000000,0.57927963,-0.81512889,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[7.149,249.900,15.000],[0.00000000,0.57927963,-0.81512889,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_11()
    MoveL [[52.811,76.460,6.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.811,76.460,5.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.811,76.460,0.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[50.154,84.006,-5.000],[0.00000000,0.48108868,-0.87667194,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.824,101.987,-5.000],[0.00000000,0.47687015,-0.87897376,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.499,115.433,-5.000],[0.00000000,0.48921072,-0.87216562,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.417,129.615,-5.000],[0.00000000,0.49972071,-0.86618659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.578,144.533,-5.000],[0.00000000,0.51004723,-0.86014640,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.979,160.191,-5.000],[0.00000000,0.52029114,-0.85398895,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.618,176.589,-5.000],[0.00000000,0.53051103,-0.84767803,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.496,193.729,-5.000],[0.00000000,0.54073995,-0.84118981,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.610,211.612,-5.000],[0.00000000,0.55099535,-0.83450831,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.961,230.240,-5.000],[0.00000000,0.56128509,-0.82762253,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.501,241.963,-5.000],[0.00000000,0.57473570,-0.81833910,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.548,249.613,-0.182],[0.00000000,0.58335565,-0.81221683,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[13.500,249.900,0.000],[0.00000000,0.59174063,-0.80612842,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[13.500,249.900,5.000],[0.00000000,0.59174063,-0.80612842,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.500,249.900,6.000],[0.00000000,0.59174063,-0.80612842,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.500,249.900,15.000],[0.00000000,0.59174063,-0.80612842,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_12()
    MoveL [[61.263,79.436,6.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.263,79.436,5.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.263,79.436,0.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.607,86.982,-5.000],[0.00000000,0.48245660,-0.87591987,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.276,104.963,-5.000],[0.00000000,0.48150517,-0.87644325,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.763,118.040,-5.000],[0.00000000,0.49819179,-0.86706686,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.472,131.892,-5.000],[0.00000000,0.50824983,-0.86120968,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.405,146.516,-5.000],[0.00000000,0.51815522,-0.85528660,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.566,161.910,-5.000],[0.00000000,0.52800625,-0.84924049,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.954,178.073,-5.000],[0.00000000,0.53785911,-0.84303474,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.571,195.003,-5.000],[0.00000000,0.54774471,-0.83664552,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.417,212.700,-5.000],[0.00000000,0.55767849,-0.83005705,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.494,231.161,-5.000],[0.00000000,0.56781730,-0.82315461,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.972,241.978,-5.000],[0.00000000,0.57552342,-0.81778530,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.856,249.900,0.000],[0.00000000,0.58105827,-0.81386196,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[19.856,249.900,5.000],[0.00000000,0.58105827,-0.81386196,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.856,249.900,6.000],[0.00000000,0.58105827,-0.81386196,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.856,249.900,15.000],[0.00000000,0.58105827,-0.81386196,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_13()
    MoveL [[68.670,85.383,6.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.670,85.383,5.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.670,85.383,0.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[66.013,92.929,-5.000],[0.00000000,0.48401629,-0.87505899,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.729,107.939,-5.000],[0.00000000,0.48632225,-0.87377953,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.027,120.647,-5.000],[0.00000000,0.50746700,-0.86167119,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.526,134.169,-5.000],[0.00000000,0.51700631,-0.85598158,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.233,148.498,-5.000],[0.00000000,0.52643859,-0.85021316,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.153,163.628,-5.000],[0.00000000,0.53585611,-0.84430932,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.289,179.556,-5.000],[0.00000000,0.54531012,-0.83823438,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.645,196.277,-5.000],[0.00000000,0.55482738,-0.83196549,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.224,213.787,-5.000],[0.00000000,0.56441982,-0.82548789,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.027,232.083,-5.000],[0.00000000,0.57426513,-0.81866939,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.475,241.996,-5.000],[0.00000000,0.58121425,-0.81375057,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.238,249.900,0.000],[0.00000000,0.58665063,-0.80984013,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[26.238,249.900,5.000],[0.00000000,0.58665063,-0.80984013,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.238,249.900,6.000],[0.00000000,0.58665063,-0.80984013,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.238,249.900,15.000],[0.00000000,0.58665063,-0.80984013,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_14()
    MoveL [[74.438,95.982,6.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[74.438,95.982,5.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[74.438,95.982,0.000],[0.00000000,0.48285571,-0.87569993,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[71.782,103.528,-5.000],[0.00000000,0.48714239,-0.87332256,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.181,110.914,-5.000],[0.00000000,0.49132717,-0.87097509,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.736,117.084,-5.000],[0.00000000,0.50445115,-0.86344023,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.291,123.255,-5.000],[0.00000000,0.51704054,-0.85596091,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.581,136.446,-5.000],[0.00000000,0.52599043,-0.85049049,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.061,150.480,-5.000],[0.00000000,0.53489541,-0.84491828,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.740,165.347,-5.000],[0.00000000,0.54383768,-0.83919043,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.625,181.040,-5.000],[0.00000000,0.55286051,-0.83327382,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.720,197.552,-5.000],[0.00000000,0.56198426,-0.82714792,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.031,214.875,-5.000],[0.00000000,0.57121574,-0.82079997,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.560,233.005,-5.000],[0.00000000,0.58075453,-0.81407873,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.005,242.017,-5.000],[0.00000000,0.58695254,-0.80962134,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.644,249.900,0.000],[0.00000000,0.59227540,-0.80573559,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.644,249.900,5.000],[0.00000000,0.59227540,-0.80573559,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.644,249.900,6.000],[0.00000000,0.59227540,-0.80573559,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.644,249.900,15.000],[0.00000000,0.59227540,-0.80573559,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_15()
    MoveL [[172.336,234.364,6.000],[0.00000000,0.81079461,-0.58533076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.336,234.364,5.000],[0.00000000,0.81079461,-0.58533076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.336,234.364,0.000],[0.00000000,0.81079461,-0.58533076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.854,231.627,-5.000],[0.00000000,0.81079461,-0.58533076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.930,230.872,-5.000],[0.00000000,0.81079461,-0.58533076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.212,228.949,-5.000],[0.00000000,0.82317265,-0.56779114,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.926,228.218,-5.000],[0.00000000,0.83530779,-0.54978259,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.640,227.486,-5.000],[0.00000000,0.84689798,-0.53175541,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.067,226.024,-5.000],[0.00000000,0.85491884,-0.51876178,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.132,224.541,-5.000],[0.00000000,0.86213288,-0.50668225,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.197,223.059,-5.000],[0.00000000,0.86880938,-0.49514672,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.603,220.058,-5.000],[0.00000000,0.88015178,-0.47469238,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.289,217.024,-5.000],[0.00000000,0.88934868,-0.45722963,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.257,213.961,-5.000],[0.00000000,0.89663772,-0.44276494,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.887,212.417,-5.000],[0.00000000,0.89975016,-0.43640537,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[239.701,211.646,-5.000],[0.00000000,0.89371557,-0.44863402,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[241.516,210.874,-5.000],[0.00000000,0.88748513,-0.46083635,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[243.182,209.796,-5.000],[0.00000000,0.87731642,-0.47991239,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[244.827,208.732,-3.775],[0.00000000,0.86687576,-0.49852424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,205.452,0.000],[0.00000000,0.86687576,-0.49852424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,205.452,5.000],[0.00000000,0.86687576,-0.49852424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,205.452,6.000],[0.00000000,0.86687576,-0.49852424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,205.452,15.000],[0.00000000,0.86687576,-0.49852424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_16()
    MoveL [[167.807,245.549,6.000],[0.00000000,0.81079461,-0.58533076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.807,245.549,5.000],[0.00000000,0.81079461,-0.58533076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.807,245.549,0.000],[0.00000000,0.81079461,-0.58533076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[175.325,242.812,-5.000],[0.00000000,0.81300728,-0.58225352,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.277,237.369,-5.000],[0.00000000,0.81737372,-0.57610780,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.734,235.659,-5.000],[0.00000000,0.83113498,-0.55607071,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.191,233.948,-5.000],[0.00000000,0.84384879,-0.53658105,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.380,230.480,-5.000],[0.00000000,0.85746107,-0.51454885,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.843,226.968,-5.000],[0.00000000,0.86841116,-0.49584479,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.584,223.413,-5.000],[0.00000000,0.87708120,-0.48034214,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.605,219.817,-5.000],[0.00000000,0.88367881,-0.46809376,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.242,217.511,-5.000],[0.00000000,0.88835784,-0.45915177,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[243.080,217.094,-5.000],[0.00000000,0.88580492,-0.46405780,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[244.909,216.184,-3.723],[0.00000000,0.88011651,-0.47475776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[246.157,215.371,-2.792],[0.00000000,0.87313297,-0.48748212,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[247.405,214.558,-1.862],[0.00000000,0.86596547,-0.50010379,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[249.900,212.931,0.000],[0.00000000,0.86596547,-0.50010379,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,212.931,5.000],[0.00000000,0.86596547,-0.50010379,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,212.931,6.000],[0.00000000,0.86596547,-0.50010379,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,212.931,15.000],[0.00000000,0.86596547,-0.50010379,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_17()
    MoveL [[181.776,249.900,6.000],[0.00000000,0.81302910,-0.58222305,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.776,249.900,5.000],[0.00000000,0.81302910,-0.58222305,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.776,249.900,0.000],[0.00000000,0.81302910,-0.58222305,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.314,247.221,-5.000],[0.00000000,0.81288955,-0.58241788,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.342,245.790,-5.000],[0.00000000,0.81281495,-0.58252198,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.829,243.831,-5.000],[0.00000000,0.82325105,-0.56767747,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.315,241.872,-5.000],[0.00000000,0.83284212,-0.55351061,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.562,237.901,-5.000],[0.00000000,0.84618703,-0.53288601,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.084,233.877,-5.000],[0.00000000,0.85676335,-0.51570977,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.880,229.801,-5.000],[0.00000000,0.86493582,-0.50188248,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.953,225.673,-5.000],[0.00000000,0.87088683,-0.49148359,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.026,224.495,-5.000],[0.00000000,0.87356578,-0.48670610,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.464,221.972,-1.810],[0.00000000,0.87906927,-0.47669406,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[248.303,221.495,-1.206],[0.00000000,0.87115434,-0.49100928,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[249.102,220.953,-0.603],[0.00000000,0.86121064,-0.50824821,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[249.900,220.410,0.000],[0.00000000,0.86121064,-0.50824821,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,220.410,5.000],[0.00000000,0.86121064,-0.50824821,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,220.410,6.000],[0.00000000,0.86121064,-0.50824821,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,220.410,15.000],[0.00000000,0.86121064,-0.50824821,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_18()
    MoveL [[206.931,249.900,6.000],[0.00000000,0.87248042,-0.48864907,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.931,249.900,5.000],[0.00000000,0.87248042,-0.48864907,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.931,249.900,0.000],[0.00000000,0.87248042,-0.48864907,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.185,249.848,-0.162],[0.00000000,0.87293560,-0.48783547,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[207.312,249.823,-0.243],[0.00000000,0.86012683,-0.51008023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[207.439,249.797,-0.324],[0.00000000,0.84675108,-0.53198929,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[207.558,249.745,-0.405],[0.00000000,0.83281765,-0.55354744,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[207.677,249.694,-0.486],[0.00000000,0.81833521,-0.57474123,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[214.302,246.817,-5.000],[0.00000000,0.82959305,-0.55836849,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.744,245.323,-5.000],[0.00000000,0.83505340,-0.55016890,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.324,240.787,-5.000],[0.00000000,0.84528847,-0.53431020,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.176,236.190,-5.000],[0.00000000,0.85301065,-0.52189350,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.404,233.191,-5.000],[0.00000000,0.85858481,-0.51267156,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.154,232.187,-5.000],[0.00000000,0.85784765,-0.51390409,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[244.301,231.529,-4.174],[0.00000000,0.85734743,-0.51473817,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[247.100,229.709,-2.087],[0.00000000,0.85649582,-0.51615395,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,227.889,0.000],[0.00000000,0.86268138,-0.50574779,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,227.889,5.000],[0.00000000,0.86268138,-0.50574779,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,227.889,6.000],[0.00000000,0.86268138,-0.50574779,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,227.889,15.000],[0.00000000,0.86268138,-0.50574779,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_19()
    MoveL [[226.166,249.900,6.000],[0.00000000,0.83544081,-0.54958043,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.166,249.900,5.000],[0.00000000,0.83544081,-0.54958043,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.166,249.900,0.000],[0.00000000,0.83544081,-0.54958043,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.365,248.798,-1.537],[0.00000000,0.83990994,-0.54272579,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.564,247.697,-3.074],[0.00000000,0.83652727,-0.54792530,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.696,246.471,-4.612],[0.00000000,0.83327153,-0.55286396,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[233.235,246.162,-5.000],[0.00000000,0.83394322,-0.55185025,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[239.472,242.578,-5.000],[0.00000000,0.84138265,-0.54043985,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.259,240.173,-5.000],[0.00000000,0.84639296,-0.53255887,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.467,238.136,-2.625],[0.00000000,0.85045781,-0.52604326,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[247.649,237.385,-1.750],[0.00000000,0.84349718,-0.53713360,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[248.774,236.553,-0.875],[0.00000000,0.83661303,-0.54779433,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[249.900,235.720,0.000],[0.00000000,0.83935408,-0.54358507,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,235.720,5.000],[0.00000000,0.83935408,-0.54358507,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,235.720,6.000],[0.00000000,0.83935408,-0.54358507,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,235.720,15.000],[0.00000000,0.83935408,-0.54358507,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_20()
    MoveL [[241.125,249.900,6.000],[0.00000000,0.84529734,-0.53429618,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[241.125,249.900,5.000],[0.00000000,0.84529734,-0.53429618,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[241.125,249.900,0.000],[0.00000000,0.84529734,-0.53429618,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.947,249.433,-0.890],[0.00000000,0.84694090,-0.53168705,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[242.768,248.966,-1.780],[0.00000000,0.83540554,-0.54963405,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[243.540,248.422,-2.669],[0.00000000,0.82354871,-0.56724555,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[245.562,246.995,-5.000],[0.00000000,0.82820103,-0.56043114,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,243.935,0.000],[0.00000000,0.83783356,-0.54592575,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,243.935,5.000],[0.00000000,0.83783356,-0.54592575,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,243.935,6.000],[0.00000000,0.83783356,-0.54592575,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,243.935,15.000],[0.00000000,0.83783356,-0.54592575,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_21()
    MoveL [[188.252,205.208,6.000],[0.00000000,0.85693847,-0.51541872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.252,205.208,5.000],[0.00000000,0.85693847,-0.51541872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.252,205.208,0.000],[0.00000000,0.85693847,-0.51541872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[180.383,206.652,-5.000],[0.00000000,0.85693847,-0.51541872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.541,207.357,-5.000],[0.00000000,0.85693847,-0.51541872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.681,208.066,-5.000],[0.00000000,0.84719887,-0.53127589,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.884,209.059,-5.000],[0.00000000,0.84365058,-0.53689263,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.087,210.053,-5.000],[0.00000000,0.85125698,-0.52474904,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.948,211.088,-5.000],[0.00000000,0.85843039,-0.51293008,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.810,212.124,-5.000],[0.00000000,0.86530197,-0.50125093,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.853,214.277,-5.000],[0.00000000,0.87787398,-0.47889171,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.221,216.513,-5.000],[0.00000000,0.88922057,-0.45747873,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.916,218.830,-5.000],[0.00000000,0.89952804,-0.43686304,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.939,221.228,-5.000],[0.00000000,0.90894003,-0.41692687,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.293,223.706,-5.000],[0.00000000,0.91756955,-0.39757529,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.978,226.265,-5.000],[0.00000000,0.92550700,-0.37873050,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.995,228.904,-5.000],[0.00000000,0.93282575,-0.36032780,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.346,231.624,-5.000],[0.00000000,0.93958609,-0.34231268,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.188,233.024,-5.000],[0.00000000,0.94437774,-0.32886273,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.031,234.423,-5.000],[0.00000000,0.94895258,-0.31541877,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.932,234.895,-5.000],[0.00000000,0.94988418,-0.31260205,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.023,236.098,0.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[41.023,236.098,5.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[41.023,236.098,6.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[41.023,236.098,15.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_22()
    MoveL [[197.818,212.563,6.000],[0.00000000,0.85693847,-0.51541872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.818,212.563,5.000],[0.00000000,0.85693847,-0.51541872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.818,212.563,0.000],[0.00000000,0.85693847,-0.51541872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.950,214.007,-5.000],[0.00000000,0.85506120,-0.51852708,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.299,216.879,-5.000],[0.00000000,0.85129367,-0.52468952,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.618,218.637,-5.000],[0.00000000,0.85896927,-0.51202715,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.440,219.556,-5.000],[0.00000000,0.86567394,-0.50060826,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.262,220.476,-5.000],[0.00000000,0.87209235,-0.48934132,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.235,222.396,-5.000],[0.00000000,0.88389390,-0.46768747,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.537,224.398,-5.000],[0.00000000,0.89458669,-0.44689446,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.170,226.480,-5.000],[0.00000000,0.90433230,-0.42682911,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.136,228.642,-5.000],[0.00000000,0.91325627,-0.40738556,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.435,230.885,-5.000],[0.00000000,0.92145796,-0.38847809,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.069,233.207,-5.000],[0.00000000,0.92901734,-0.37003618,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.037,235.610,-5.000],[0.00000000,0.93599964,-0.35200096,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.340,238.092,-5.000],[0.00000000,0.94245868,-0.33432267,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.978,240.654,-5.000],[0.00000000,0.95025195,-0.31148231,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.261,241.980,-5.000],[0.00000000,0.95129092,-0.30829464,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.352,243.183,0.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.352,243.183,5.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.352,243.183,6.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.352,243.183,15.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_23()
    MoveL [[202.535,220.808,6.000],[0.00000000,0.85693847,-0.51541872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[202.535,220.808,5.000],[0.00000000,0.85693847,-0.51541872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[202.535,220.808,0.000],[0.00000000,0.85693847,-0.51541872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.666,222.252,-5.000],[0.00000000,0.85645608,-0.51621989,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.916,225.693,-5.000],[0.00000000,0.85530358,-0.51812719,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.149,227.221,-5.000],[0.00000000,0.86643710,-0.49928624,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.715,228.828,-5.000],[0.00000000,0.87868348,-0.47740479,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.616,230.516,-5.000],[0.00000000,0.88974740,-0.45645324,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.853,232.283,-5.000],[0.00000000,0.89981108,-0.43627975,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.425,234.130,-5.000],[0.00000000,0.90901395,-0.41676569,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.333,236.057,-5.000],[0.00000000,0.91746503,-0.39781644,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.578,238.064,-5.000],[0.00000000,0.92525116,-0.37935511,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.160,240.150,-5.000],[0.00000000,0.93244258,-0.36131820,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.078,242.315,-5.000],[0.00000000,0.93909686,-0.34365257,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.333,244.560,-5.000],[0.00000000,0.94526174,-0.32631311,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.926,246.885,-5.000],[0.00000000,0.95153438,-0.30754239,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.018,248.544,-5.000],[0.00000000,0.95193489,-0.30630045,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.109,249.747,0.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[35.109,249.747,5.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.109,249.747,6.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.109,249.747,15.000],[0.00000000,0.95222426,-0.30539966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_24()
    MoveL [[204.152,229.622,6.000],[0.00000000,0.93590188,0.35226080,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.152,229.622,5.000],[0.00000000,0.93590188,0.35226080,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.152,229.622,0.000],[0.00000000,0.93590188,0.35226080,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.284,231.066,-5.000],[0.00000000,0.93543786,0.35349116,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.534,234.507,-5.000],[0.00000000,0.93432565,0.35642050,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.680,235.804,-5.000],[0.00000000,0.94068636,0.33927744,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.168,237.180,-5.000],[0.00000000,0.94753282,0.31965851,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.998,238.635,-5.000],[0.00000000,0.95373536,0.30064739,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.169,240.168,-5.000],[0.00000000,0.95936858,0.28215584,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.680,241.781,-5.000],[0.00000000,0.96449144,0.26411409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.530,243.472,-5.000],[0.00000000,0.96915154,0.24646560,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.721,245.242,-5.000],[0.00000000,0.97338793,0.22916356,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.250,247.092,-5.000],[0.00000000,0.97723307,0.21216861,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.320,248.844,-5.000],[0.00000000,0.97975305,0.20020977,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[83.119,249.020,-4.241],[0.00000000,0.97999517,0.19902126,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[76.391,249.900,0.000],[0.00000000,0.98089234,0.19455130,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[76.391,249.900,5.000],[0.00000000,0.98089234,0.19455130,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.391,249.900,6.000],[0.00000000,0.98089234,0.19455130,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.391,249.900,15.000],[0.00000000,0.98089234,0.19455130,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_25()
    MoveL [[202.671,239.004,6.000],[0.00000000,0.93590188,0.35226080,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[202.671,239.004,5.000],[0.00000000,0.93590188,0.35226080,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[202.671,239.004,0.000],[0.00000000,0.93590188,0.35226080,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.803,240.448,-5.000],[0.00000000,0.93448383,0.35600557,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.151,243.321,-5.000],[0.00000000,0.93161870,0.36343720,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.211,244.388,-5.000],[0.00000000,0.93567555,0.35286153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.621,245.532,-5.000],[0.00000000,0.94315463,0.33235423,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.380,246.754,-5.000],[0.00000000,0.94989723,0.31256240,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.485,248.053,-5.000],[0.00000000,0.95599597,0.29337981,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.498,248.966,-5.000],[0.00000000,0.95866450,0.28453889,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.934,249.431,-2.754],[0.00000000,0.95996261,0.28012817,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.553,249.900,0.000],[0.00000000,0.96045991,0.27841831,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[128.553,249.900,5.000],[0.00000000,0.96045991,0.27841831,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.553,249.900,6.000],[0.00000000,0.96045991,0.27841831,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.553,249.900,15.000],[0.00000000,0.96045991,0.27841831,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_26()
    MoveL [[196.340,249.277,6.000],[0.00000000,0.93148903,0.36376942,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.340,249.277,5.000],[0.00000000,0.93148903,0.36376942,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.340,249.277,0.000],[0.00000000,0.93148903,0.36376942,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.369,249.588,-5.000],[0.00000000,0.93148903,0.36376942,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.399,249.900,0.000],[0.00000000,0.93148903,0.36376942,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.399,249.900,5.000],[0.00000000,0.93148903,0.36376942,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.399,249.900,6.000],[0.00000000,0.93148903,0.36376942,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.399,249.900,15.000],[0.00000000,0.93148903,0.36376942,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_27()
    MoveL [[52.398,116.238,6.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.398,116.238,5.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.398,116.238,0.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[56.370,109.294,-5.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[56.447,109.159,-5.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[57.926,106.573,-5.000],[0.00000000,0.67735245,0.73565866,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.571,104.090,-5.000],[0.00000000,0.66841819,0.74378567,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.215,101.606,-5.000],[0.00000000,0.66615919,0.74580958,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.642,96.745,-5.000],[0.00000000,0.66167920,0.74978706,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.206,91.989,-5.000],[0.00000000,0.65727177,0.75365365,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.908,87.336,-5.000],[0.00000000,0.65296080,0.75739171,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.748,82.785,-5.000],[0.00000000,0.64877033,0.76098427,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.726,78.334,-5.000],[0.00000000,0.64472434,0.76441515,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.843,73.983,-5.000],[0.00000000,0.64084655,0.76766900,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.100,69.729,-5.000],[0.00000000,0.63716033,0.77073128,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.497,65.572,-5.000],[0.00000000,0.63368853,0.77358829,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.036,61.511,-5.000],[0.00000000,0.63045341,0.77622709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.716,57.544,-5.000],[0.00000000,0.62747659,0.77863542,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.539,53.671,-5.000],[0.00000000,0.62227173,0.78280131,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.618,46.202,-5.000],[0.00000000,0.62037703,0.78430373,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.281,39.098,-5.000],[0.00000000,0.61725769,0.78676104,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.535,32.356,-5.000],[0.00000000,0.61564255,0.78802554,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.388,25.973,-5.000],[0.00000000,0.61568695,0.78799085,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.847,19.947,-5.000],[0.00000000,0.62995846,0.77662883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.820,16.383,-5.000],[0.00000000,0.63208067,0.77490259,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.943,12.741,0.000],[0.00000000,0.63424381,0.77313310,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[176.943,12.741,5.000],[0.00000000,0.63424381,0.77313310,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[176.943,12.741,6.000],[0.00000000,0.63424381,0.77313310,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[176.943,12.741,15.000],[0.00000000,0.63424381,0.77313310,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_28()
    MoveL [[44.105,118.042,6.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.105,118.042,5.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.105,118.042,0.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[48.077,111.098,-5.000],[0.00000000,0.68545681,0.72811329,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.456,103.444,-5.000],[0.00000000,0.68124049,0.73205970,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.735,98.256,-5.000],[0.00000000,0.67403442,0.73869994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.160,93.171,-5.000],[0.00000000,0.66961261,0.74271055,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.731,88.189,-5.000],[0.00000000,0.66525311,0.74661790,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.447,83.307,-5.000],[0.00000000,0.66097943,0.75040402,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.311,78.526,-5.000],[0.00000000,0.65681528,0.75405152,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.320,73.844,-5.000],[0.00000000,0.65278446,0.75754370,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.476,69.261,-5.000],[0.00000000,0.64891063,0.76086464,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.779,64.777,-5.000],[0.00000000,0.64521722,0.76399917,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.230,60.389,-5.000],[0.00000000,0.64172726,0.76693293,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.829,56.098,-5.000],[0.00000000,0.63846329,0.76965228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.577,51.903,-5.000],[0.00000000,0.63544729,0.77214425,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.473,47.803,-5.000],[0.00000000,0.63019398,0.77643773,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.716,39.887,-5.000],[0.00000000,0.62817073,0.77807554,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.562,32.348,-5.000],[0.00000000,0.62489373,0.78070983,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.016,25.183,-5.000],[0.00000000,0.62309286,0.78214787,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.084,18.390,-5.000],[0.00000000,0.62292816,0.78227905,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.768,11.968,-5.000],[0.00000000,0.63348044,0.77375870,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.937,4.725,-5.000],[0.00000000,0.63398849,0.77334248,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.060,1.084,0.000],[0.00000000,0.63424381,0.77313310,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[180.060,1.084,5.000],[0.00000000,0.63424381,0.77313310,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[180.060,1.084,6.000],[0.00000000,0.63424381,0.77313310,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[180.060,1.084,15.000],[0.00000000,0.63424381,0.77313310,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_29()
    MoveL [[37.534,116.836,6.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.534,116.836,5.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.534,116.836,0.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[41.507,109.892,-5.000],[0.00000000,0.68742680,0.72625367,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.985,100.315,-5.000],[0.00000000,0.68488811,0.72864826,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.254,94.906,-5.000],[0.00000000,0.68138419,0.73192594,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.678,89.598,-5.000],[0.00000000,0.67700892,0.73597481,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.255,84.388,-5.000],[0.00000000,0.67268760,0.73992662,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.987,79.278,-5.000],[0.00000000,0.66844342,0.74376300,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.873,74.267,-5.000],[0.00000000,0.66429989,0.74746616,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.914,69.354,-5.000],[0.00000000,0.66028066,0.75101894,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.109,64.540,-5.000],[0.00000000,0.65640937,0.75440489,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.459,59.824,-5.000],[0.00000000,0.65270946,0.75760831,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.963,55.205,-5.000],[0.00000000,0.64920409,0.76061426,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.623,50.684,-5.000],[0.00000000,0.64591597,0.76340851,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.437,46.261,-5.000],[0.00000000,0.64286736,0.76597752,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.407,41.935,-5.000],[0.00000000,0.63757573,0.77038768,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.813,33.573,-5.000],[0.00000000,0.63544370,0.77214720,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.843,25.598,-5.000],[0.00000000,0.63203479,0.77494001,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.498,18.010,-5.000],[0.00000000,0.63007742,0.77653232,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.780,10.807,-5.000],[0.00000000,0.62973496,0.77681007,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.689,3.989,-5.000],[0.00000000,0.63483671,0.77264633,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[155.333,3.669,-5.000],[0.00000000,0.63446227,0.77295383,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[162.493,0.100,0.000],[0.00000000,0.63028796,0.77636144,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[162.493,0.100,5.000],[0.00000000,0.63028796,0.77636144,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.493,0.100,6.000],[0.00000000,0.63028796,0.77636144,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.493,0.100,15.000],[0.00000000,0.63028796,0.77636144,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_30()
    MoveL [[32.064,113.707,6.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.064,113.707,5.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.064,113.707,0.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.036,106.763,-5.000],[0.00000000,0.68886387,0.72489073,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.515,97.185,-5.000],[0.00000000,0.68831409,0.72541279,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.774,91.556,-5.000],[0.00000000,0.68825256,0.72547117,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.196,86.024,-5.000],[0.00000000,0.68391403,0.72956261,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.780,80.588,-5.000],[0.00000000,0.67962270,0.73356185,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.527,75.250,-5.000],[0.00000000,0.67540154,0.73745017,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.436,70.008,-5.000],[0.00000000,0.67127392,0.74120937,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.508,64.865,-5.000],[0.00000000,0.66726338,0.74482185,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.742,59.819,-5.000],[0.00000000,0.66339351,0.74827071,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.138,54.871,-5.000],[0.00000000,0.65968779,0.75153977,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.696,50.022,-5.000],[0.00000000,0.65616942,0.75461360,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.416,45.271,-5.000],[0.00000000,0.65286126,0.75747751,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.298,40.619,-5.000],[0.00000000,0.64978571,0.76011745,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.341,36.066,-5.000],[0.00000000,0.64446441,0.76463431,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.911,27.258,-5.000],[0.00000000,0.64224067,0.76650305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.124,18.848,-5.000],[0.00000000,0.63872205,0.76943755,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.980,10.836,-5.000],[0.00000000,0.63663348,0.77116653,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.636,4.954,-5.000],[0.00000000,0.64080122,0.76770684,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[136.323,3.926,-5.000],[0.00000000,0.63652198,0.77125856,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[137.476,3.224,-4.156],[0.00000000,0.63359450,0.77366530,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[140.411,1.662,-2.078],[0.00000000,0.62631287,0.77957180,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.346,0.100,0.000],[0.00000000,0.63037533,0.77629050,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.346,0.100,5.000],[0.00000000,0.63037533,0.77629050,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.346,0.100,6.000],[0.00000000,0.63037533,0.77629050,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.346,0.100,15.000],[0.00000000,0.63037533,0.77629050,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_31()
    MoveL [[27.693,108.654,6.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.693,108.654,5.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.693,108.654,0.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[31.666,101.710,-5.000],[0.00000000,0.69034451,0.72348079,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.044,94.056,-5.000],[0.00000000,0.69153565,0.72234233,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.294,88.206,-5.000],[0.00000000,0.69467960,0.71931930,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.714,82.450,-5.000],[0.00000000,0.69036958,0.72345687,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.305,76.788,-5.000],[0.00000000,0.68610138,0.72750594,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.067,71.221,-5.000],[0.00000000,0.68189785,0.73144741,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.999,65.749,-5.000],[0.00000000,0.67778223,0.73526270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.102,60.375,-5.000],[0.00000000,0.67377801,0.73893382,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.375,55.097,-5.000],[0.00000000,0.66990873,0.74244346,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.817,49.918,-5.000],[0.00000000,0.66619786,0.74577504,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.429,44.838,-5.000],[0.00000000,0.66266864,0.74891273,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.210,39.858,-5.000],[0.00000000,0.65934398,0.75184142,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.158,34.978,-5.000],[0.00000000,0.65624636,0.75454669,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.275,30.198,-5.000],[0.00000000,0.65090275,0.75916112,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.008,20.944,-5.000],[0.00000000,0.64860204,0.76112771,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.406,12.098,-5.000],[0.00000000,0.64499287,0.76418859,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.671,5.615,-5.000],[0.00000000,0.64801485,0.76162770,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.487,4.345,-5.000],[0.00000000,0.64307191,0.76580580,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[120.462,3.663,-4.257],[0.00000000,0.64041390,0.76802997,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[123.363,1.882,-2.128],[0.00000000,0.63273800,0.77436595,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.265,0.100,0.000],[0.00000000,0.63665526,0.77114855,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[126.265,0.100,5.000],[0.00000000,0.63665526,0.77114855,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.265,0.100,6.000],[0.00000000,0.63665526,0.77114855,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.265,0.100,15.000],[0.00000000,0.63665526,0.77114855,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_32()
    MoveL [[25.045,100.591,6.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.045,100.591,5.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.045,100.591,0.000],[0.00000000,0.68926225,0.72451194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.018,93.647,-5.000],[0.00000000,0.69307869,0.72086194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.574,90.927,-5.000],[0.00000000,0.69456854,0.71942653,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.813,84.856,-5.000],[0.00000000,0.70070174,0.71345432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.232,78.876,-5.000],[0.00000000,0.69641331,0.71764093,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.830,72.988,-5.000],[0.00000000,0.69216252,0.72174168,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.606,67.192,-5.000],[0.00000000,0.68797212,0.72573712,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.562,61.491,-5.000],[0.00000000,0.68386528,0.72960830,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.696,55.885,-5.000],[0.00000000,0.67986545,0.73333688,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.008,50.376,-5.000],[0.00000000,0.67599612,0.73690519,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.497,44.966,-5.000],[0.00000000,0.67228074,0.74029630,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.162,39.655,-5.000],[0.00000000,0.66874254,0.74349406,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.003,34.445,-5.000],[0.00000000,0.66540445,0.74648303,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.019,29.336,-5.000],[0.00000000,0.66228898,0.74924850,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.209,24.330,-5.000],[0.00000000,0.65692933,0.75395216,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.106,14.629,-5.000],[0.00000000,0.65456435,0.75600629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.147,8.185,-5.000],[0.00000000,0.65549497,0.75519954,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.687,5.348,-5.000],[0.00000000,0.64918388,0.76063151,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[104.561,4.728,-5.000],[0.00000000,0.64768021,0.76191229,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[107.387,2.724,-2.835],[0.00000000,0.64282716,0.76601125,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.087,0.100,0.000],[0.00000000,0.64774529,0.76185696,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[111.087,0.100,5.000],[0.00000000,0.64774529,0.76185696,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.087,0.100,6.000],[0.00000000,0.64774529,0.76185696,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.087,0.100,15.000],[0.00000000,0.64774529,0.76185696,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_33()
    MoveL [[151.027,14.097,6.000],[0.00000000,0.98277142,0.18482513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.027,14.097,5.000],[0.00000000,0.98277142,0.18482513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.027,14.097,0.000],[0.00000000,0.98277142,0.18482513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.372,21.746,-5.000],[0.00000000,0.98258494,0.18581397,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.668,29.233,-5.000],[0.00000000,0.98240144,0.18678174,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.517,48.863,-5.000],[0.00000000,0.98123250,0.19282836,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.880,68.027,-5.000],[0.00000000,0.97953791,0.20125973,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.758,86.728,-5.000],[0.00000000,0.97765459,0.21021776,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.150,104.967,-5.000],[0.00000000,0.97555715,0.21974588,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.054,122.747,-5.000],[0.00000000,0.97321633,0.22989122,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.469,140.071,-5.000],[0.00000000,0.97059839,0.24070472,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.393,156.941,-5.000],[0.00000000,0.96844966,0.24920925,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.637,164.673,-5.000],[0.00000000,0.96807596,0.25065702,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.908,172.571,0.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.908,172.571,5.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.908,172.571,6.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.908,172.571,15.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_34()
    MoveL [[140.091,8.997,6.000],[0.00000000,0.98277142,0.18482513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.091,8.997,5.000],[0.00000000,0.98277142,0.18482513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.091,8.997,0.000],[0.00000000,0.98277142,0.18482513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.436,16.646,-5.000],[0.00000000,0.98264809,0.18547973,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.101,31.860,-5.000],[0.00000000,0.98240148,0.18678153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.908,51.351,-5.000],[0.00000000,0.98123259,0.19282790,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.230,70.367,-5.000],[0.00000000,0.97953802,0.20125919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.067,88.909,-5.000],[0.00000000,0.97765473,0.21021711,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.417,106.978,-5.000],[0.00000000,0.97555732,0.21974511,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.281,124.576,-5.000],[0.00000000,0.97321655,0.22989030,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.658,141.704,-5.000],[0.00000000,0.97059866,0.24070362,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.546,158.365,-5.000],[0.00000000,0.96844982,0.24920865,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.074,174.075,-5.000],[0.00000000,0.96794648,0.25115654,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.345,181.974,0.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.345,181.974,5.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.345,181.974,6.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.345,181.974,15.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_35()
    MoveL [[130.600,8.612,6.000],[0.00000000,0.98277142,0.18482513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.600,8.612,5.000],[0.00000000,0.98277142,0.18482513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.600,8.612,0.000],[0.00000000,0.98277142,0.18482513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.945,16.261,-5.000],[0.00000000,0.98266248,0.18540347,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.534,34.487,-5.000],[0.00000000,0.98240152,0.18678131,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.299,53.839,-5.000],[0.00000000,0.98123268,0.19282744,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.580,72.707,-5.000],[0.00000000,0.97953814,0.20125864,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.375,91.090,-5.000],[0.00000000,0.97765487,0.21021645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.685,108.989,-5.000],[0.00000000,0.97555750,0.21974432,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.509,126.405,-5.000],[0.00000000,0.97321677,0.22988936,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.847,143.338,-5.000],[0.00000000,0.97059894,0.24070249,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.699,159.788,-5.000],[0.00000000,0.96844998,0.24920804,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.727,178.609,-5.000],[0.00000000,0.96791695,0.25127033,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.998,186.508,0.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[172.998,186.508,5.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.998,186.508,6.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.998,186.508,15.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_36()
    MoveL [[122.033,11.239,6.000],[0.00000000,0.98277142,0.18482513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.033,11.239,5.000],[0.00000000,0.98277142,0.18482513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.033,11.239,0.000],[0.00000000,0.98277142,0.18482513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.378,18.888,-5.000],[0.00000000,0.98266249,0.18540340,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.966,37.113,-5.000],[0.00000000,0.98240156,0.18678110,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.691,56.327,-5.000],[0.00000000,0.98123278,0.19282697,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.930,75.047,-5.000],[0.00000000,0.97953825,0.20125807,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.684,93.271,-5.000],[0.00000000,0.97765501,0.21021578,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.953,111.001,-5.000],[0.00000000,0.97555768,0.21974352,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.737,128.234,-5.000],[0.00000000,0.97321700,0.22988840,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.036,144.971,-5.000],[0.00000000,0.97059923,0.24070133,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.851,161.212,-5.000],[0.00000000,0.96845014,0.24920741,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.880,180.033,-5.000],[0.00000000,0.96791700,0.25127014,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.151,187.931,0.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[164.151,187.931,5.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.151,187.931,6.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.151,187.931,15.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_37()
    MoveL [[114.389,16.878,6.000],[0.00000000,0.98277142,0.18482513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[114.389,16.878,5.000],[0.00000000,0.98277142,0.18482513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[114.389,16.878,0.000],[0.00000000,0.98277142,0.18482513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[116.734,24.527,-5.000],[0.00000000,0.98264813,0.18547951,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.399,39.740,-5.000],[0.00000000,0.98240160,0.18678088,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.082,58.815,-5.000],[0.00000000,0.98123287,0.19282649,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.280,77.386,-5.000],[0.00000000,0.97953837,0.20125750,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.992,95.452,-5.000],[0.00000000,0.97765516,0.21021510,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.220,113.012,-5.000],[0.00000000,0.97555786,0.21974270,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.964,130.063,-5.000],[0.00000000,0.97321723,0.22988741,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.225,146.605,-5.000],[0.00000000,0.97059953,0.24070015,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.004,162.635,-5.000],[0.00000000,0.96845030,0.24920676,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.532,178.346,-5.000],[0.00000000,0.96794665,0.25115591,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.803,186.244,0.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.803,186.244,5.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.803,186.244,6.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.803,186.244,15.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_38()
    MoveL [[108.191,27.232,6.000],[0.00000000,0.98277142,0.18482513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[108.191,27.232,5.000],[0.00000000,0.98277142,0.18482513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[108.191,27.232,0.000],[0.00000000,0.98277142,0.18482513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[110.536,34.880,-5.000],[0.00000000,0.98258505,0.18581342,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.832,42.367,-5.000],[0.00000000,0.98240164,0.18678066,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.474,61.303,-5.000],[0.00000000,0.98123297,0.19282600,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.630,79.726,-5.000],[0.00000000,0.97953849,0.20125692,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.301,97.634,-5.000],[0.00000000,0.97765531,0.21021440,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.488,115.023,-5.000],[0.00000000,0.97555805,0.21974187,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.192,131.892,-5.000],[0.00000000,0.97321747,0.22988641,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.415,148.239,-5.000],[0.00000000,0.97059983,0.24069893,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.157,164.059,-5.000],[0.00000000,0.96845047,0.24920610,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.401,171.791,-5.000],[0.00000000,0.96807637,0.25065542,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.672,179.689,0.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.672,179.689,5.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.672,179.689,6.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.672,179.689,15.000],[0.00000000,0.96769195,0.25213545,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_39()
    MoveL [[175.332,151.090,6.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.332,151.090,5.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.332,151.090,0.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[172.804,143.500,-5.000],[0.00000000,0.98579179,0.16797188,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.329,136.070,-5.000],[0.00000000,0.98662035,0.16303460,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.000,127.280,-5.000],[0.00000000,0.98400743,0.17812741,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.672,118.491,-5.000],[0.00000000,0.98128137,0.19257952,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.343,109.701,-5.000],[0.00000000,0.97845318,0.20646882,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.014,100.911,-5.000],[0.00000000,0.97553167,0.21985897,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.685,92.121,-5.000],[0.00000000,0.97252397,0.23280277,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.356,83.332,-5.000],[0.00000000,0.96943592,0.24534463,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.699,65.752,-5.000],[0.00000000,0.96303722,0.26936835,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.308,51.214,-5.000],[0.00000000,0.95693253,0.29031041,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.918,36.677,-5.000],[0.00000000,0.95057205,0.31050408,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.528,22.139,-5.000],[0.00000000,0.94396863,0.33003520,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.138,7.601,-5.000],[0.00000000,0.93713212,0.34897478,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.357,0.100,0.000],[0.00000000,0.93351609,0.35853551,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[119.357,0.100,5.000],[0.00000000,0.93351609,0.35853551,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.357,0.100,6.000],[0.00000000,0.93351609,0.35853551,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.357,0.100,15.000],[0.00000000,0.93351609,0.35853551,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_40()
    MoveL [[169.385,161.589,6.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.385,161.589,5.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.385,161.589,0.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[166.856,153.999,-5.000],[0.00000000,0.98524778,0.17113393,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.828,138.902,-5.000],[0.00000000,0.98588945,0.16739769,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.654,130.053,-5.000],[0.00000000,0.98310853,0.18302355,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.481,121.204,-5.000],[0.00000000,0.98020100,0.19800507,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.307,112.355,-5.000],[0.00000000,0.97717846,0.21242000,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.134,103.506,-5.000],[0.00000000,0.97405025,0.22633186,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.961,94.657,-5.000],[0.00000000,0.97082395,0.23979337,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.787,85.808,-5.000],[0.00000000,0.96750580,0.25284882,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.440,68.110,-5.000],[0.00000000,0.96061379,0.27788695,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.139,52.995,-5.000],[0.00000000,0.95411483,0.29944096,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.838,37.880,-5.000],[0.00000000,0.94735086,0.32019734,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.536,22.764,-5.000],[0.00000000,0.94033503,0.34024997,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.235,7.649,-5.000],[0.00000000,0.93307724,0.35967606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.587,0.100,0.000],[0.00000000,0.92936420,0.36916416,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[112.587,0.100,5.000],[0.00000000,0.92936420,0.36916416,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.587,0.100,6.000],[0.00000000,0.92936420,0.36916416,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.587,0.100,15.000],[0.00000000,0.92936420,0.36916416,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_41()
    MoveL [[161.879,167.410,6.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.879,167.410,5.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.879,167.410,0.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[159.350,159.820,-5.000],[0.00000000,0.98498502,0.17263984,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.326,141.734,-5.000],[0.00000000,0.98513980,0.17175442,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.308,132.826,-5.000],[0.00000000,0.98218591,0.18791179,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.290,123.917,-5.000],[0.00000000,0.97909138,0.20342089,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.272,115.009,-5.000],[0.00000000,0.97586843,0.21835935,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.254,106.101,-5.000],[0.00000000,0.97252690,0.23279054,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.236,97.193,-5.000],[0.00000000,0.96907483,0.24676704,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.218,88.284,-5.000],[0.00000000,0.96551888,0.26033303,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.200,79.376,-5.000],[0.00000000,0.96186459,0.27352606,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.182,70.468,-5.000],[0.00000000,0.95811660,0.28637839,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.988,54.774,-5.000],[0.00000000,0.95121440,0.30853066,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.795,39.081,-5.000],[0.00000000,0.94403854,0.32983516,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.601,23.388,-5.000],[0.00000000,0.93660234,0.35039413,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.407,7.695,-5.000],[0.00000000,0.92891571,0.37029125,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.894,0.100,0.000],[0.00000000,0.92510799,0.37970410,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.894,0.100,5.000],[0.00000000,0.92510799,0.37970410,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.894,0.100,6.000],[0.00000000,0.92510799,0.37970410,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.894,0.100,15.000],[0.00000000,0.92510799,0.37970410,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_42()
    MoveL [[153.377,170.242,6.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.377,170.242,5.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.377,170.242,0.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.849,162.652,-5.000],[0.00000000,0.98475887,0.17392516,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.824,144.566,-5.000],[0.00000000,0.98437192,0.17610200,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.962,135.598,-5.000],[0.00000000,0.98123790,0.19280091,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.099,126.631,-5.000],[0.00000000,0.97794826,0.20884731,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.237,117.663,-5.000],[0.00000000,0.97451586,0.22431861,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.374,108.696,-5.000],[0.00000000,0.97095109,0.23927805,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.511,99.728,-5.000],[0.00000000,0.96726248,0.25377805,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.649,90.761,-5.000],[0.00000000,0.96345711,0.26786264,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.786,81.793,-5.000],[0.00000000,0.95954091,0.28156924,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.924,72.825,-5.000],[0.00000000,0.95551887,0.29492997,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.862,56.551,-5.000],[0.00000000,0.94889370,0.31559585,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.801,40.277,-5.000],[0.00000000,0.94207722,0.33539604,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.740,24.002,-5.000],[0.00000000,0.93507779,0.35444256,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.678,7.728,-5.000],[0.00000000,0.92790095,0.37282681,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.571,0.951,-0.564],[0.00000000,0.92486089,0.38030559,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[99.270,0.100,0.000],[0.00000000,0.92848168,0.37137821,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[99.270,0.100,5.000],[0.00000000,0.92848168,0.37137821,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.270,0.100,6.000],[0.00000000,0.92848168,0.37137821,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.270,0.100,15.000],[0.00000000,0.92848168,0.37137821,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_43()
    MoveL [[143.880,170.085,6.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.880,170.085,5.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.880,170.085,0.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[141.351,162.495,-5.000],[0.00000000,0.98447997,0.17549696,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.322,147.398,-5.000],[0.00000000,0.98358642,0.18043766,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.615,138.371,-5.000],[0.00000000,0.98027005,0.19766292,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.908,129.344,-5.000],[0.00000000,0.97678298,0.21423121,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.201,120.317,-5.000],[0.00000000,0.97313867,0.23021976,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.494,111.291,-5.000],[0.00000000,0.96934804,0.24569162,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.787,102.264,-5.000],[0.00000000,0.96542012,0.26069906,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.080,93.237,-5.000],[0.00000000,0.96136239,0.27528594,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.373,84.210,-5.000],[0.00000000,0.95718118,0.28948953,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.666,75.183,-5.000],[0.00000000,0.95288182,0.30334180,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.747,58.325,-5.000],[0.00000000,0.94577009,0.32483678,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.829,41.467,-5.000],[0.00000000,0.93845117,0.34541193,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.910,24.609,-5.000],[0.00000000,0.93093370,0.36518822,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.991,7.751,-5.000],[0.00000000,0.92322331,0.38426388,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.562,2.853,-1.811],[0.00000000,0.92094743,0.38968683,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.659,0.100,0.000],[0.00000000,0.92414528,0.38204123,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[92.659,0.100,5.000],[0.00000000,0.92414528,0.38204123,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.659,0.100,6.000],[0.00000000,0.92414528,0.38204123,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.659,0.100,15.000],[0.00000000,0.92414528,0.38204123,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_44()
    MoveL [[132.824,165.249,6.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.824,165.249,5.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.824,165.249,0.000],[0.00000000,0.98491983,0.17301137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.296,157.659,-5.000],[0.00000000,0.98385800,0.17895093,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.821,150.230,-5.000],[0.00000000,0.98278392,0.18475870,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.269,141.144,-5.000],[0.00000000,0.97928066,0.20250774,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.717,132.058,-5.000],[0.00000000,0.97559110,0.21959507,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.166,122.971,-5.000],[0.00000000,0.97172931,0.23609773,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.614,113.885,-5.000],[0.00000000,0.96770677,0.25207857,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.062,104.799,-5.000],[0.00000000,0.96353297,0.26758965,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.511,95.713,-5.000],[0.00000000,0.95921584,0.28267467,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.959,86.627,-5.000],[0.00000000,0.95476209,0.29737072,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.407,77.541,-5.000],[0.00000000,0.95017741,0.31170961,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.648,60.094,-5.000],[0.00000000,0.94293253,0.33298386,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.889,42.647,-5.000],[0.00000000,0.93551036,0.35329926,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.131,25.200,-5.000],[0.00000000,0.92791702,0.37278680,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.372,7.753,-5.000],[0.00000000,0.92015583,0.39155235,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.554,4.756,-3.058],[0.00000000,0.91880565,0.39471026,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.048,0.100,0.000],[0.00000000,0.92333184,0.38400302,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.048,0.100,5.000],[0.00000000,0.92333184,0.38400302,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.048,0.100,6.000],[0.00000000,0.92333184,0.38400302,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.048,0.100,15.000],[0.00000000,0.92333184,0.38400302,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_45()
    MoveL [[81.426,0.100,6.000],[0.00000000,0.99140631,0.13081870,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.426,0.100,5.000],[0.00000000,0.99140631,0.13081870,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.426,0.100,0.000],[0.00000000,0.99140631,0.13081870,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[83.170,4.146,-2.753],[0.00000000,0.99195970,0.12655418,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.649,7.422,-5.000],[0.00000000,0.99235884,0.12338531,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.486,15.918,-5.000],[0.00000000,0.99334685,0.11516092,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.818,26.877,-5.000],[0.00000000,0.99497536,0.10012012,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.157,37.017,-5.000],[0.00000000,0.99651615,0.08339996,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.491,46.333,-5.000],[0.00000000,0.99790129,0.06475348,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.805,54.820,-5.000],[0.00000000,0.99903601,0.04389827,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.082,62.475,-5.000],[0.00000000,0.99971853,0.02372474,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.700,65.990,-5.000],[0.00000000,0.99996787,0.00801661,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.300,69.296,-5.000],[0.00000000,0.99998497,-0.00548259,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.879,72.394,-5.000],[0.00000000,0.99980409,-0.01979333,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.433,75.285,-5.000],[0.00000000,0.99951898,-0.03101319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.708,81.073,-5.000],[0.00000000,0.99945797,-0.03292070,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.096,86.985,0.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[136.096,86.985,5.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.096,86.985,6.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.096,86.985,15.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_46()
    MoveL [[71.706,0.100,6.000],[0.00000000,0.99113490,0.13285937,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.706,0.100,5.000],[0.00000000,0.99113490,0.13285937,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.706,0.100,0.000],[0.00000000,0.99113490,0.13285937,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[74.842,7.460,-5.000],[0.00000000,0.99180548,0.12775717,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[74.955,7.725,-5.000],[0.00000000,0.99182912,0.12757353,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[80.371,19.720,-5.000],[0.00000000,0.99334729,0.11515708,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.822,30.922,-5.000],[0.00000000,0.99497588,0.10011491,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.301,41.328,-5.000],[0.00000000,0.99651675,0.08339282,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.801,50.934,-5.000],[0.00000000,0.99790193,0.06474360,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.314,59.738,-5.000],[0.00000000,0.99903661,0.04388451,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.829,67.737,-5.000],[0.00000000,0.99971878,0.02371413,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.583,71.435,-5.000],[0.00000000,0.99996791,0.00801096,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.333,74.931,-5.000],[0.00000000,0.99998493,-0.00548929,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.075,78.226,-5.000],[0.00000000,0.99980394,-0.01980125,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.810,81.321,-5.000],[0.00000000,0.99951884,-0.03101749,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.528,93.082,-5.000],[0.00000000,0.99943601,-0.03358070,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.917,98.995,0.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[134.917,98.995,5.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.917,98.995,6.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.917,98.995,15.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_47()
    MoveL [[61.985,0.100,6.000],[0.00000000,0.99103581,0.13359646,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.985,0.100,5.000],[0.00000000,0.99103581,0.13359646,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.985,0.100,0.000],[0.00000000,0.99103581,0.13359646,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[65.110,7.464,-5.000],[0.00000000,0.99152982,0.12987920,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.739,11.303,-5.000],[0.00000000,0.99178181,0.12794077,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.257,23.522,-5.000],[0.00000000,0.99334772,0.11515339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.826,34.967,-5.000],[0.00000000,0.99497638,0.10010994,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.445,45.638,-5.000],[0.00000000,0.99651732,0.08338606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.112,55.535,-5.000],[0.00000000,0.99790253,0.06473437,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.823,64.656,-5.000],[0.00000000,0.99903717,0.04387180,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.576,73.000,-5.000],[0.00000000,0.99971901,0.02370443,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.466,76.880,-5.000],[0.00000000,0.99996795,0.00800587,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.365,80.567,-5.000],[0.00000000,0.99998490,-0.00549526,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.272,84.059,-5.000],[0.00000000,0.99980380,-0.01980824,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.187,87.357,-5.000],[0.00000000,0.99951873,-0.03102125,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.027,101.446,-5.000],[0.00000000,0.99943092,-0.03373182,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.416,107.359,0.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.416,107.359,5.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.416,107.359,6.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.416,107.359,15.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_48()
    MoveL [[52.289,0.100,6.000],[0.00000000,0.99146506,0.13037267,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.289,0.100,5.000],[0.00000000,0.99146506,0.13037267,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.289,0.100,0.000],[0.00000000,0.99146506,0.13037267,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[52.974,1.687,-1.081],[0.00000000,0.99114647,0.13277300,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.406,7.468,-5.000],[0.00000000,0.99138222,0.13100112,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.524,14.882,-5.000],[0.00000000,0.99167995,0.12872793,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.142,27.323,-5.000],[0.00000000,0.99334813,0.11514985,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.830,39.012,-5.000],[0.00000000,0.99497686,0.10010520,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.589,49.949,-5.000],[0.00000000,0.99651785,0.08337967,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.422,60.136,-5.000],[0.00000000,0.99790309,0.06472571,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.332,69.573,-5.000],[0.00000000,0.99903769,0.04386004,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.323,78.262,-5.000],[0.00000000,0.99971922,0.02369552,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.350,82.325,-5.000],[0.00000000,0.99996799,0.00800126,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.398,86.202,-5.000],[0.00000000,0.99998487,-0.00550061,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.469,89.891,-5.000],[0.00000000,0.99980367,-0.01981445,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.563,93.393,-5.000],[0.00000000,0.99951862,-0.03102458,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.404,107.483,-5.000],[0.00000000,0.99943089,-0.03373280,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.793,113.395,0.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[123.793,113.395,5.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.793,113.395,6.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.793,113.395,15.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_49()
    MoveL [[42.616,0.100,6.000],[0.00000000,0.99047521,0.13769119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.616,0.100,5.000],[0.00000000,0.99047521,0.13769119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.616,0.100,0.000],[0.00000000,0.99047521,0.13769119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[44.673,5.061,-3.357],[0.00000000,0.99064959,0.13643087,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.692,7.485,-5.000],[0.00000000,0.99084046,0.13503767,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.309,18.461,-5.000],[0.00000000,0.99168028,0.12872535,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.027,31.125,-5.000],[0.00000000,0.99334853,0.11514644,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.834,43.057,-5.000],[0.00000000,0.99497731,0.10010067,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.733,54.260,-5.000],[0.00000000,0.99651836,0.08337361,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.733,64.737,-5.000],[0.00000000,0.99790362,0.06471758,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.841,74.491,-5.000],[0.00000000,0.99903816,0.04384912,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.070,83.524,-5.000],[0.00000000,0.99971942,0.02368731,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.233,87.771,-5.000],[0.00000000,0.99996802,0.00799707,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.431,91.837,-5.000],[0.00000000,0.99998484,-0.00550544,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.666,95.724,-5.000],[0.00000000,0.99980356,-0.01981999,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.940,99.429,-5.000],[0.00000000,0.99951853,-0.03102754,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.659,111.190,-5.000],[0.00000000,0.99943590,-0.03358406,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.048,117.103,0.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[115.048,117.103,5.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.048,117.103,6.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.048,117.103,15.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_50()
    MoveL [[32.943,0.100,6.000],[0.00000000,0.99027916,0.13909414,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.943,0.100,5.000],[0.00000000,0.99027916,0.13909414,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.943,0.100,0.000],[0.00000000,0.99027916,0.13909414,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[35.986,7.499,-5.000],[0.00000000,0.99052230,0.13735197,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[36.371,8.435,-5.000],[0.00000000,0.99055286,0.13713142,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[42.093,22.039,-5.000],[0.00000000,0.99168061,0.12872286,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.913,34.927,-5.000],[0.00000000,0.99334891,0.11514317,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.838,47.102,-5.000],[0.00000000,0.99497775,0.10009633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.877,58.571,-5.000],[0.00000000,0.99651884,0.08336786,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.043,69.338,-5.000],[0.00000000,0.99790412,0.06470993,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.350,79.409,-5.000],[0.00000000,0.99903861,0.04383896,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.817,88.786,-5.000],[0.00000000,0.99971960,0.02367972,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.116,93.216,-5.000],[0.00000000,0.99996805,0.00799324,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.464,97.473,-5.000],[0.00000000,0.99998482,-0.00550982,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.863,101.556,-5.000],[0.00000000,0.99980347,-0.01982498,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.317,105.465,-5.000],[0.00000000,0.99951845,-0.03103020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.592,111.253,-5.000],[0.00000000,0.99945768,-0.03292929,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.981,117.166,0.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[102.981,117.166,5.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[102.981,117.166,6.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[102.981,117.166,15.000],[0.00000000,0.99939188,-0.03486925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_51()
    MoveL [[3.678,165.100,6.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.678,165.100,5.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.678,165.100,0.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.561,159.680,-5.000],[0.00000000,0.67957015,-0.73361053,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.321,154.374,-5.000],[0.00000000,0.67909994,-0.73404582,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.943,142.624,-5.000],[0.00000000,0.67612888,-0.73678337,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.941,131.206,-5.000],[0.00000000,0.67190778,-0.74063482,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.315,120.123,-5.000],[0.00000000,0.66730916,-0.74478083,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.062,109.376,-5.000],[0.00000000,0.66228205,-0.74925462,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.181,98.969,-5.000],[0.00000000,0.65676632,-0.75409416,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.671,88.906,-5.000],[0.00000000,0.65069061,-0.75934296,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.530,79.190,-5.000],[0.00000000,0.64396973,-0.76505097,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.756,69.826,-5.000],[0.00000000,0.63650136,-0.77127558,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.346,60.821,-5.000],[0.00000000,0.62816195,-0.77808262,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.300,52.182,-5.000],[0.00000000,0.61880133,-0.78554752,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.614,43.919,-5.000],[0.00000000,0.61111346,-0.79154301,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.283,37.632,-5.000],[0.00000000,0.60976627,-0.79258129,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.053,31.209,0.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[129.053,31.209,5.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.053,31.209,6.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.053,31.209,15.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_52()
    MoveL [[3.806,177.167,6.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.806,177.167,5.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.806,177.167,0.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.689,171.746,-5.000],[0.00000000,0.67973239,-0.73346021,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.393,160.964,-5.000],[0.00000000,0.67909984,-0.73404591,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.084,149.150,-5.000],[0.00000000,0.67612865,-0.73678359,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.156,137.662,-5.000],[0.00000000,0.67190749,-0.74063508,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.609,126.501,-5.000],[0.00000000,0.66730878,-0.74478117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.441,115.669,-5.000],[0.00000000,0.66228156,-0.74925506,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.939,113.101,-5.000],[0.00000000,0.66146832,-0.74997311,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.516,107.365,0.000],[0.00000000,0.65964952,-0.75157335,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[76.516,107.365,5.000],[0.00000000,0.65964952,-0.75157335,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.516,107.365,6.000],[0.00000000,0.65964952,-0.75157335,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.516,107.365,15.000],[0.00000000,0.65964952,-0.75157335,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_53()
    MoveL [[76.516,107.365,6.000],[0.00000000,0.65964952,-0.75157335,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.516,107.365,5.000],[0.00000000,0.65964952,-0.75157335,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.516,107.365,0.000],[0.00000000,0.65964952,-0.75157335,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[78.652,105.168,-1.915],[0.00000000,0.65676568,-0.75409472,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.038,101.577,-5.000],[0.00000000,0.65462479,-0.75595396,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.241,95.000,-5.000],[0.00000000,0.65068976,-0.75934369,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.206,85.167,-5.000],[0.00000000,0.64396858,-0.76505194,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.546,75.673,-5.000],[0.00000000,0.63649980,-0.77127687,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.261,66.520,-5.000],[0.00000000,0.62815979,-0.77808436,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.349,57.715,-5.000],[0.00000000,0.61879830,-0.78554991,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.809,49.261,-5.000],[0.00000000,0.61111168,-0.79154439,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.295,36.486,-5.000],[0.00000000,0.60930013,-0.79293969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.065,30.063,0.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[141.065,30.063,5.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.065,30.063,6.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.065,30.063,15.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_54()
    MoveL [[7.560,185.892,6.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[7.560,185.892,5.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[7.560,185.892,0.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[13.444,180.471,-5.000],[0.00000000,0.67976937,-0.73342594,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.464,167.555,-5.000],[0.00000000,0.67909974,-0.73404601,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.225,155.676,-5.000],[0.00000000,0.67612842,-0.73678379,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.371,144.117,-5.000],[0.00000000,0.67190720,-0.74063535,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.903,132.879,-5.000],[0.00000000,0.66730840,-0.74478151,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.821,121.962,-5.000],[0.00000000,0.66228107,-0.74925548,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.606,119.098,-5.000],[0.00000000,0.66140536,-0.75002863,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.183,113.362,0.000],[0.00000000,0.65964898,-0.75157383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[83.183,113.362,5.000],[0.00000000,0.65964898,-0.75157383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.183,113.362,6.000],[0.00000000,0.65964898,-0.75157383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.183,113.362,15.000],[0.00000000,0.65964898,-0.75157383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_55()
    MoveL [[83.183,113.362,6.000],[0.00000000,0.65964898,-0.75157383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.183,113.362,5.000],[0.00000000,0.65964898,-0.75157383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.183,113.362,0.000],[0.00000000,0.65964898,-0.75157383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[85.123,111.367,-1.740],[0.00000000,0.65676505,-0.75409527,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.702,107.571,-5.000],[0.00000000,0.65452511,-0.75604026,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.810,101.094,-5.000],[0.00000000,0.65068892,-0.75934441,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.882,91.145,-5.000],[0.00000000,0.64396746,-0.76505288,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.337,81.520,-5.000],[0.00000000,0.63649828,-0.77127812,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.176,72.220,-5.000],[0.00000000,0.62815771,-0.77808605,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.398,63.247,-5.000],[0.00000000,0.61879539,-0.78555220,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.003,54.604,-5.000],[0.00000000,0.61110998,-0.79154570,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.368,39.299,-5.000],[0.00000000,0.60919351,-0.79302161,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.138,32.876,0.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.138,32.876,5.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.138,32.876,6.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.138,32.876,15.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_56()
    MoveL [[13.632,192.482,6.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.632,192.482,5.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.632,192.482,0.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[19.516,187.062,-5.000],[0.00000000,0.67976934,-0.73342597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.536,174.145,-5.000],[0.00000000,0.67909964,-0.73404610,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.366,162.202,-5.000],[0.00000000,0.67612819,-0.73678400,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.586,150.572,-5.000],[0.00000000,0.67190691,-0.74063561,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.198,139.257,-5.000],[0.00000000,0.66730804,-0.74478184,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.200,128.255,-5.000],[0.00000000,0.66228060,-0.74925590,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.273,125.095,-5.000],[0.00000000,0.66134656,-0.75008048,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.850,119.360,0.000],[0.00000000,0.65964844,-0.75157431,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[89.850,119.360,5.000],[0.00000000,0.65964844,-0.75157431,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[89.850,119.360,6.000],[0.00000000,0.65964844,-0.75157431,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[89.850,119.360,15.000],[0.00000000,0.65964844,-0.75157431,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_57()
    MoveL [[89.850,119.360,6.000],[0.00000000,0.65964844,-0.75157431,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[89.850,119.360,5.000],[0.00000000,0.65964844,-0.75157431,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[89.850,119.360,0.000],[0.00000000,0.65964844,-0.75157431,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[91.594,117.565,-1.564],[0.00000000,0.65676443,-0.75409581,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.366,113.566,-5.000],[0.00000000,0.65442743,-0.75612482,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.380,107.188,-5.000],[0.00000000,0.65068810,-0.75934511,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.558,97.122,-5.000],[0.00000000,0.64396637,-0.76505380,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.128,87.366,-5.000],[0.00000000,0.63649681,-0.77127934,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.091,77.919,-5.000],[0.00000000,0.62815569,-0.77808767,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.447,68.780,-5.000],[0.00000000,0.61879260,-0.78555440,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.197,59.946,-5.000],[0.00000000,0.61110835,-0.79154696,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.562,44.641,-5.000],[0.00000000,0.60919303,-0.79302198,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.332,38.219,0.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[157.332,38.219,5.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[157.332,38.219,6.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[157.332,38.219,15.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_58()
    MoveL [[22.021,196.938,6.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.021,196.938,5.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.021,196.938,0.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[27.904,191.518,-5.000],[0.00000000,0.67973229,-0.73346030,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.607,180.736,-5.000],[0.00000000,0.67909954,-0.73404619,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.507,168.728,-5.000],[0.00000000,0.67612797,-0.73678421,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.801,157.028,-5.000],[0.00000000,0.67190663,-0.74063587,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.492,145.635,-5.000],[0.00000000,0.66730767,-0.74478216,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.580,134.548,-5.000],[0.00000000,0.66228013,-0.74925632,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.940,131.092,-5.000],[0.00000000,0.66129151,-0.75012901,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.517,125.357,0.000],[0.00000000,0.65964791,-0.75157477,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[96.517,125.357,5.000],[0.00000000,0.65964791,-0.75157477,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.517,125.357,6.000],[0.00000000,0.65964791,-0.75157477,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.517,125.357,15.000],[0.00000000,0.65964791,-0.75157477,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_59()
    MoveL [[96.517,125.357,6.000],[0.00000000,0.65964791,-0.75157477,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.517,125.357,5.000],[0.00000000,0.65964791,-0.75157477,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.517,125.357,0.000],[0.00000000,0.65964791,-0.75157477,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[98.065,123.764,-1.388],[0.00000000,0.65676382,-0.75409634,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.030,119.560,-5.000],[0.00000000,0.65433168,-0.75620768,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.950,113.282,-5.000],[0.00000000,0.65068730,-0.75934579,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.234,103.100,-5.000],[0.00000000,0.64396530,-0.76505470,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.919,93.213,-5.000],[0.00000000,0.63649538,-0.77128052,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.006,83.619,-5.000],[0.00000000,0.62815374,-0.77808925,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.496,74.313,-5.000],[0.00000000,0.61878992,-0.78555651,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.391,65.289,-5.000],[0.00000000,0.61110679,-0.79154816,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.878,52.513,-5.000],[0.00000000,0.60929849,-0.79294095,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.648,46.090,0.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[162.648,46.090,5.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.648,46.090,6.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.648,46.090,15.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_60()
    MoveL [[34.036,198.053,6.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.036,198.053,5.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.036,198.053,0.000],[0.00000000,0.68005021,-0.73316554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.920,192.632,-5.000],[0.00000000,0.67956990,-0.73361077,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.679,187.326,-5.000],[0.00000000,0.67909945,-0.73404628,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.648,175.254,-5.000],[0.00000000,0.67612775,-0.73678441,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.017,163.483,-5.000],[0.00000000,0.67190635,-0.74063612,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.787,152.013,-5.000],[0.00000000,0.66730732,-0.74478248,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.960,140.840,-5.000],[0.00000000,0.66227967,-0.74925672,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.537,129.963,-5.000],[0.00000000,0.65676322,-0.75409686,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.519,119.376,-5.000],[0.00000000,0.65068652,-0.75934646,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.910,109.077,-5.000],[0.00000000,0.64396426,-0.76505557,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.709,99.060,-5.000],[0.00000000,0.63649399,-0.77128167,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.920,89.318,-5.000],[0.00000000,0.62815186,-0.77809077,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.545,79.845,-5.000],[0.00000000,0.61878734,-0.78555854,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.586,70.631,-5.000],[0.00000000,0.61110529,-0.79154932,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.254,64.344,-5.000],[0.00000000,0.60976214,-0.79258447,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.024,57.921,0.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.024,57.921,5.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.024,57.921,6.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.024,57.921,15.000],[0.00000000,0.60838818,-0.79363960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_61()
    MoveL [[160.896,54.932,6.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.896,54.932,5.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.896,54.932,0.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[168.865,55.632,-5.000],[0.00000000,0.91803506,-0.39649921,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.666,56.317,-5.000],[0.00000000,0.91774976,-0.39715914,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.141,56.847,-5.000],[0.00000000,0.91619742,-0.40072721,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.335,57.366,-5.000],[0.00000000,0.91442750,-0.40474975,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.262,57.875,-5.000],[0.00000000,0.91297970,-0.40800498,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.930,58.376,-5.000],[0.00000000,0.91177345,-0.41069354,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.347,58.870,-5.000],[0.00000000,0.91075295,-0.41295165,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.516,59.356,-5.000],[0.00000000,0.90987839,-0.41487507,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.442,59.837,-5.000],[0.00000000,0.90912055,-0.41653310,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.907,60.018,-5.000],[0.00000000,0.90912518,-0.41652300,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.127,60.310,-0.484],[0.00000000,0.90913267,-0.41650665,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[249.900,60.344,0.000],[0.00000000,0.90949722,-0.41571001,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,60.344,5.000],[0.00000000,0.90949722,-0.41571001,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,60.344,6.000],[0.00000000,0.90949722,-0.41571001,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,60.344,15.000],[0.00000000,0.90949722,-0.41571001,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_62()
    MoveL [[153.629,45.299,6.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.629,45.299,5.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.629,45.299,0.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[161.598,45.999,-5.000],[0.00000000,0.91813329,-0.39627170,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.450,47.390,-5.000],[0.00000000,0.91774926,-0.39716028,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.827,47.912,-5.000],[0.00000000,0.91619666,-0.40072893,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.943,48.425,-5.000],[0.00000000,0.91442710,-0.40475064,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.806,48.931,-5.000],[0.00000000,0.91297948,-0.40800547,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.422,49.429,-5.000],[0.00000000,0.91177332,-0.41069383,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.795,49.920,-5.000],[0.00000000,0.91075287,-0.41295182,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.926,50.405,-5.000],[0.00000000,0.90987834,-0.41487518,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.820,50.884,-5.000],[0.00000000,0.90912052,-0.41653317,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.907,51.049,-5.000],[0.00000000,0.90927614,-0.41619335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.476,51.356,-0.265],[0.00000000,0.90956402,-0.41556382,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[249.900,51.377,0.000],[0.00000000,0.91035732,-0.41382309,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,51.377,5.000],[0.00000000,0.91035732,-0.41382309,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,51.377,6.000],[0.00000000,0.91035732,-0.41382309,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,51.377,15.000],[0.00000000,0.91035732,-0.41382309,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_63()
    MoveL [[151.274,36.097,6.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.274,36.097,5.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.274,36.097,0.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[159.243,36.796,-5.000],[0.00000000,0.91815559,-0.39622004,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.233,38.463,-5.000],[0.00000000,0.91774875,-0.39716146,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.512,38.978,-5.000],[0.00000000,0.91619589,-0.40073069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.551,39.485,-5.000],[0.00000000,0.91442670,-0.40475155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.350,39.986,-5.000],[0.00000000,0.91297926,-0.40800597,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.914,40.481,-5.000],[0.00000000,0.91177319,-0.41069412,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.242,40.970,-5.000],[0.00000000,0.91075279,-0.41295200,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.337,41.453,-5.000],[0.00000000,0.90987829,-0.41487529,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.198,41.931,-5.000],[0.00000000,0.90912048,-0.41653325,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.907,42.081,-5.000],[0.00000000,0.91067831,-0.41311622,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.825,42.402,-0.047],[0.00000000,0.91396092,-0.40580222,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[249.900,42.409,0.000],[0.00000000,0.91900893,-0.39423672,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,42.409,5.000],[0.00000000,0.91900893,-0.39423672,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,42.409,6.000],[0.00000000,0.91900893,-0.39423672,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,42.409,15.000],[0.00000000,0.91900893,-0.39423672,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_64()
    MoveL [[152.057,27.170,6.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[152.057,27.170,5.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[152.057,27.170,0.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[160.027,27.870,-5.000],[0.00000000,0.91815543,-0.39622039,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.017,29.537,-5.000],[0.00000000,0.91774823,-0.39716267,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.198,30.043,-5.000],[0.00000000,0.91619510,-0.40073251,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.158,30.545,-5.000],[0.00000000,0.91442629,-0.40475248,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.895,31.042,-5.000],[0.00000000,0.91297903,-0.40800648,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.406,31.534,-5.000],[0.00000000,0.91177305,-0.41069441,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.690,32.020,-5.000],[0.00000000,0.91075271,-0.41295218,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.747,32.502,-5.000],[0.00000000,0.90987824,-0.41487540,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.575,32.978,-5.000],[0.00000000,0.90915767,-0.41645206,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.907,33.114,-5.000],[0.00000000,0.90906484,-0.41665467,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,33.441,0.000],[0.00000000,0.90884192,-0.41714071,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,33.441,5.000],[0.00000000,0.90884192,-0.41714071,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,33.441,6.000],[0.00000000,0.90884192,-0.41714071,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,33.441,15.000],[0.00000000,0.90884192,-0.41714071,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_65()
    MoveL [[155.979,18.519,6.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.979,18.519,5.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.979,18.519,0.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[163.949,19.219,-5.000],[0.00000000,0.91813276,-0.39627292,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.800,20.610,-5.000],[0.00000000,0.91774769,-0.39716393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.883,21.108,-5.000],[0.00000000,0.91619428,-0.40073438,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.766,21.604,-5.000],[0.00000000,0.91442587,-0.40475342,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.439,22.097,-5.000],[0.00000000,0.91297880,-0.40800699,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.898,22.586,-5.000],[0.00000000,0.91177292,-0.41069471,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.138,23.071,-5.000],[0.00000000,0.91075263,-0.41295235,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.157,23.550,-5.000],[0.00000000,0.90987818,-0.41487551,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.953,24.025,-5.000],[0.00000000,0.90915893,-0.41644933,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.907,24.145,-5.000],[0.00000000,0.90907413,-0.41663440,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,24.473,0.000],[0.00000000,0.90884446,-0.41713516,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,24.473,5.000],[0.00000000,0.90884446,-0.41713516,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,24.473,6.000],[0.00000000,0.90884446,-0.41713516,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,24.473,15.000],[0.00000000,0.90884446,-0.41713516,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_66()
    MoveL [[164.813,10.299,6.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.813,10.299,5.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.813,10.299,0.000],[0.00000000,0.91832603,-0.39582484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[172.783,10.999,-5.000],[0.00000000,0.91803373,-0.39650229,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.584,11.683,-5.000],[0.00000000,0.91774713,-0.39716522,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.569,12.174,-5.000],[0.00000000,0.91619343,-0.40073631,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.374,12.664,-5.000],[0.00000000,0.91442544,-0.40475439,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.984,13.153,-5.000],[0.00000000,0.91297857,-0.40800752,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.390,13.639,-5.000],[0.00000000,0.91177278,-0.41069501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.586,14.121,-5.000],[0.00000000,0.91075255,-0.41295254,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.567,14.599,-5.000],[0.00000000,0.90987813,-0.41487563,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.331,15.072,-5.000],[0.00000000,0.90916027,-0.41644640,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.907,15.177,-5.000],[0.00000000,0.90908401,-0.41661284,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,15.504,0.000],[0.00000000,0.90884719,-0.41712921,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,15.504,5.000],[0.00000000,0.90884719,-0.41712921,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,15.504,6.000],[0.00000000,0.90884719,-0.41712921,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,15.504,15.000],[0.00000000,0.90884719,-0.41712921,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_67()
    MoveL [[200.070,47.305,6.000],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.070,47.305,5.000],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.070,47.305,0.000],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.476,43.533,-2.861],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.536,40.713,-5.000],[0.00000000,0.98899840,0.14792619,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[195.106,40.088,-5.000],[0.00000000,0.98967172,0.14335228,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[192.399,36.901,-5.000],[0.00000000,0.98909191,0.14729966,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.691,33.715,-5.000],[0.00000000,0.98519272,0.17145056,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.771,30.386,-5.000],[0.00000000,0.98082924,0.19486918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.850,27.056,-5.000],[0.00000000,0.97606794,0.21746581,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.716,23.580,-5.000],[0.00000000,0.97082503,0.23978898,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.582,20.104,-5.000],[0.00000000,0.96520146,0.26150743,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.227,17.557,-5.000],[0.00000000,0.96079467,0.27726087,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.873,15.009,-5.000],[0.00000000,0.95618090,0.29277652,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[172.600,14.714,-4.749],[0.00000000,0.95563260,0.29456125,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[171.741,13.784,-3.957],[0.00000000,0.95109831,0.30888834,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[170.881,12.854,-3.166],[0.00000000,0.94635496,0.32312891,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[169.295,10.879,-1.583],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.709,8.905,0.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[167.709,8.905,5.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.709,8.905,6.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.709,8.905,15.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_68()
    MoveL [[195.614,53.476,6.000],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.614,53.476,5.000],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.614,53.476,0.000],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.080,46.884,-5.000],[0.00000000,0.98603741,0.16652394,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.200,44.150,-5.000],[0.00000000,0.98617627,0.16569964,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.844,40.807,-5.000],[0.00000000,0.98164171,0.19073426,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.489,37.465,-5.000],[0.00000000,0.97670322,0.21459457,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.908,33.959,-5.000],[0.00000000,0.97160096,0.23662541,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.327,30.453,-5.000],[0.00000000,0.96619002,0.25783105,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.520,26.784,-5.000],[0.00000000,0.96033149,0.27886094,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.714,23.115,-5.000],[0.00000000,0.95416383,0.29928479,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.133,19.853,-5.000],[0.00000000,0.94830864,0.31734954,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.553,16.591,-5.000],[0.00000000,0.94219284,0.33507111,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[167.650,15.450,-4.091],[0.00000000,0.93999207,0.34119629,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[163.551,10.348,0.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[163.551,10.348,5.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[163.551,10.348,6.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[163.551,10.348,15.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_69()
    MoveL [[188.257,55.429,6.000],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.257,55.429,5.000],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.257,55.429,0.000],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.579,51.534,-2.954],[0.00000000,0.98569982,0.16851076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.724,48.837,-5.000],[0.00000000,0.98274270,0.18497778,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[183.294,48.212,-5.000],[0.00000000,0.98201761,0.18878933,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[182.292,46.463,-5.000],[0.00000000,0.97695224,0.21345800,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.290,44.713,-5.000],[0.00000000,0.97133793,0.23770282,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.287,41.214,-5.000],[0.00000000,0.96595752,0.25870075,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.045,37.532,-5.000],[0.00000000,0.96026005,0.27910684,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.803,33.850,-5.000],[0.00000000,0.95434953,0.29869210,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.325,29.987,-5.000],[0.00000000,0.94800160,0.31826557,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.846,26.125,-5.000],[0.00000000,0.94141962,0.33723746,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.951,23.304,-5.000],[0.00000000,0.93618421,0.35150978,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.055,20.482,-5.000],[0.00000000,0.93079431,0.36554337,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[165.831,20.149,-4.749],[0.00000000,0.93014621,0.36718936,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[164.419,18.046,-3.166],[0.00000000,0.93318519,0.35939587,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.832,16.072,-1.583],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.246,14.098,0.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[161.246,14.098,5.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.246,14.098,6.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.246,14.098,15.000],[0.00000000,0.94063213,0.33942775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_70()
    MoveL [[89.972,54.635,6.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[89.972,54.635,5.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[89.972,54.635,0.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[97.940,53.916,-5.000],[0.00000000,0.87923872,-0.47638144,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.739,53.212,-5.000],[0.00000000,0.87887438,-0.47705327,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.305,51.710,-5.000],[0.00000000,0.87655480,-0.48130207,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.223,50.071,-5.000],[0.00000000,0.87321381,-0.48733730,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.498,48.295,-5.000],[0.00000000,0.86950701,-0.49392059,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.134,46.379,-5.000],[0.00000000,0.86537427,-0.50112610,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.135,44.320,-5.000],[0.00000000,0.86074228,-0.50904098,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.507,42.116,-5.000],[0.00000000,0.85552101,-0.51776810,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.255,39.763,-5.000],[0.00000000,0.84959897,-0.52742922,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.388,37.254,-5.000],[0.00000000,0.84283706,-0.53816882,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.915,34.584,-5.000],[0.00000000,0.83506025,-0.55015850,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.846,31.741,-5.000],[0.00000000,0.82604660,-0.56360182,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.193,28.714,-5.000],[0.00000000,0.81490493,-0.57959465,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[242.404,28.635,-5.000],[0.00000000,0.81473244,-0.57983709,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[249.900,25.841,0.000],[0.00000000,0.80854818,-0.58842998,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,25.841,5.000],[0.00000000,0.80854818,-0.58842998,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,25.841,6.000],[0.00000000,0.80854818,-0.58842998,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,25.841,15.000],[0.00000000,0.80854818,-0.58842998,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_71()
    MoveL [[81.118,46.437,6.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.118,46.437,5.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.118,46.437,0.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[89.085,45.718,-5.000],[0.00000000,0.87936442,-0.47614936,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.933,44.287,-5.000],[0.00000000,0.87887450,-0.47705306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.386,42.796,-5.000],[0.00000000,0.87655507,-0.48130158,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.182,41.171,-5.000],[0.00000000,0.87321416,-0.48733667,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.323,39.411,-5.000],[0.00000000,0.86950748,-0.49391978,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.812,37.516,-5.000],[0.00000000,0.86537489,-0.50112503,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.651,35.483,-5.000],[0.00000000,0.86074312,-0.50903956,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.843,33.311,-5.000],[0.00000000,0.85552216,-0.51776619,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.393,30.997,-5.000],[0.00000000,0.84960058,-0.52742663,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.305,28.539,-5.000],[0.00000000,0.84283933,-0.53816528,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.584,25.931,-5.000],[0.00000000,0.83506348,-0.55015360,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.237,23.168,-5.000],[0.00000000,0.82605127,-0.56359497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.271,20.243,-5.000],[0.00000000,0.81551962,-0.57872943,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.447,19.074,-5.000],[0.00000000,0.81303378,-0.58221652,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.564,17.560,-2.259],[0.00000000,0.80978971,-0.58672023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[247.694,17.144,-1.506],[0.00000000,0.80070368,-0.59906061,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[248.797,16.659,-0.753],[0.00000000,0.79142962,-0.61126030,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[249.900,16.175,0.000],[0.00000000,0.79142962,-0.61126030,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,16.175,5.000],[0.00000000,0.79142962,-0.61126030,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,16.175,6.000],[0.00000000,0.79142962,-0.61126030,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,16.175,15.000],[0.00000000,0.79142962,-0.61126030,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_72()
    MoveL [[77.174,37.795,6.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.174,37.795,5.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.174,37.795,0.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[85.142,37.076,-5.000],[0.00000000,0.87939310,-0.47609639,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.128,35.362,-5.000],[0.00000000,0.87887461,-0.47705284,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.468,33.882,-5.000],[0.00000000,0.87655534,-0.48130109,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.141,32.270,-5.000],[0.00000000,0.87321451,-0.48733604,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.148,30.528,-5.000],[0.00000000,0.86950795,-0.49391895,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.490,28.653,-5.000],[0.00000000,0.86537553,-0.50112393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.167,26.646,-5.000],[0.00000000,0.86074399,-0.50903810,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.180,24.506,-5.000],[0.00000000,0.85552335,-0.51776422,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.531,22.232,-5.000],[0.00000000,0.84960225,-0.52742394,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.222,19.823,-5.000],[0.00000000,0.84284170,-0.53816156,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.254,17.278,-5.000],[0.00000000,0.83506689,-0.55014842,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.629,14.595,-5.000],[0.00000000,0.82605626,-0.56358767,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.349,11.771,-5.000],[0.00000000,0.81552700,-0.57871903,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.506,9.507,-5.000],[0.00000000,0.80535640,-0.59279092,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.418,8.803,-3.726],[0.00000000,0.80214762,-0.59712578,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,6.458,0.000],[0.00000000,0.79436267,-0.60744378,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,6.458,5.000],[0.00000000,0.79436267,-0.60744378,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,6.458,6.000],[0.00000000,0.79436267,-0.60744378,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,6.458,15.000],[0.00000000,0.79436267,-0.60744378,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_73()
    MoveL [[76.369,28.871,6.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.369,28.871,5.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.369,28.871,0.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[84.336,28.152,-5.000],[0.00000000,0.87939314,-0.47609632,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.322,26.438,-5.000],[0.00000000,0.87887473,-0.47705262,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.550,24.968,-5.000],[0.00000000,0.87655561,-0.48130059,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.100,23.370,-5.000],[0.00000000,0.87321488,-0.48733539,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.973,21.644,-5.000],[0.00000000,0.86950843,-0.49391810,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.168,19.790,-5.000],[0.00000000,0.86537618,-0.50112281,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.682,17.809,-5.000],[0.00000000,0.86074488,-0.50903660,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.517,15.701,-5.000],[0.00000000,0.85552459,-0.51776219,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.669,13.467,-5.000],[0.00000000,0.84960399,-0.52742115,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.139,11.108,-5.000],[0.00000000,0.84284418,-0.53815768,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.923,8.626,-5.000],[0.00000000,0.83507050,-0.55014294,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.020,6.022,-5.000],[0.00000000,0.82606158,-0.56357986,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.427,3.300,-5.000],[0.00000000,0.81553500,-0.57870775,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[234.722,2.824,-5.000],[0.00000000,0.81541654,-0.57887466,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[241.142,0.462,-0.724],[0.00000000,0.81482851,-0.57970208,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[242.243,0.100,0.000],[0.00000000,0.81978842,-0.57266652,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[242.243,0.100,5.000],[0.00000000,0.81978842,-0.57266652,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[242.243,0.100,6.000],[0.00000000,0.81978842,-0.57266652,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[242.243,0.100,15.000],[0.00000000,0.81978842,-0.57266652,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_74()
    MoveL [[78.701,19.663,6.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.701,19.663,5.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.701,19.663,0.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.668,18.944,-5.000],[0.00000000,0.87936454,-0.47614914,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.517,17.513,-5.000],[0.00000000,0.87887485,-0.47705240,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.632,16.054,-5.000],[0.00000000,0.87655589,-0.48130008,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.059,14.470,-5.000],[0.00000000,0.87321524,-0.48733473,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.798,12.760,-5.000],[0.00000000,0.86950892,-0.49391723,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.845,10.927,-5.000],[0.00000000,0.86537684,-0.50112166,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.198,8.971,-5.000],[0.00000000,0.86074579,-0.50903505,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.854,6.895,-5.000],[0.00000000,0.85552586,-0.51776008,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.808,4.701,-5.000],[0.00000000,0.84960579,-0.52741824,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.056,2.392,-5.000],[0.00000000,0.84418773,-0.53604765,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[205.713,1.989,-5.000],[0.00000000,0.84379052,-0.53667267,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[213.487,0.100,0.000],[0.00000000,0.84192198,-0.53959928,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[213.487,0.100,5.000],[0.00000000,0.84192198,-0.53959928,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[213.487,0.100,6.000],[0.00000000,0.84192198,-0.53959928,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[213.487,0.100,15.000],[0.00000000,0.84192198,-0.53959928,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_75()
    MoveL [[85.944,10.012,6.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[85.944,10.012,5.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[85.944,10.012,0.000],[0.00000000,0.87961038,-0.47569483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[93.912,9.292,-5.000],[0.00000000,0.87923901,-0.47638089,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.711,8.588,-5.000],[0.00000000,0.87887497,-0.47705218,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.713,7.141,-5.000],[0.00000000,0.87655618,-0.48129957,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.018,5.570,-5.000],[0.00000000,0.87321562,-0.48733406,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.623,3.877,-5.000],[0.00000000,0.86950943,-0.49391635,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.523,2.064,-5.000],[0.00000000,0.86537753,-0.50112048,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.557,1.267,-5.000],[0.00000000,0.86444680,-0.50272430,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.341,0.193,-0.707],[0.00000000,0.86318794,-0.50488275,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[169.528,0.164,-0.589],[0.00000000,0.87014788,-0.49279069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[169.714,0.134,-0.471],[0.00000000,0.87693845,-0.48060270,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[169.902,0.126,-0.354],[0.00000000,0.88355831,-0.46832117,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[170.091,0.117,-0.236],[0.00000000,0.89000618,-0.45594847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[170.468,0.100,0.000],[0.00000000,0.89000618,-0.45594847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[170.468,0.100,5.000],[0.00000000,0.89000618,-0.45594847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[170.468,0.100,6.000],[0.00000000,0.89000618,-0.45594847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[170.468,0.100,15.000],[0.00000000,0.89000618,-0.45594847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_76()
    MoveL [[249.900,20.250,6.000],[0.00000000,0.52996041,-0.84802238,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,20.250,5.000],[0.00000000,0.52996041,-0.84802238,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,20.250,0.000],[0.00000000,0.52996041,-0.84802238,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.327,21.443,-0.827],[0.00000000,0.52996041,-0.84802238,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[248.754,22.636,-1.654],[0.00000000,0.54275985,-0.83988793,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[248.110,23.791,-2.481],[0.00000000,0.55543446,-0.83156031,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[246.148,27.312,-5.000],[0.00000000,0.55927532,-0.82898198,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[245.207,29.000,-5.000],[0.00000000,0.56111274,-0.82773939,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[241.497,35.248,-5.000],[0.00000000,0.57242637,-0.81995613,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.624,41.379,-5.000],[0.00000000,0.58369555,-0.81197260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.590,47.391,-5.000],[0.00000000,0.59489974,-0.80379991,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.394,53.283,-5.000],[0.00000000,0.60601862,-0.79545046,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.037,59.053,-5.000],[0.00000000,0.61703229,-0.78693784,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.521,64.701,-5.000],[0.00000000,0.62792145,-0.77827672,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.846,70.225,-5.000],[0.00000000,0.63866763,-0.76948272,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.013,75.624,-5.000],[0.00000000,0.64925336,-0.76057220,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.024,80.898,-5.000],[0.00000000,0.65966231,-0.75156213,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.879,86.045,-5.000],[0.00000000,0.66987943,-0.74246990,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.580,91.066,-5.000],[0.00000000,0.67989107,-0.73331312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.127,95.958,-5.000],[0.00000000,0.68968508,-0.72410944,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.523,100.723,-5.000],[0.00000000,0.70158526,-0.71258552,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.864,109.868,-5.000],[0.00000000,0.71760956,-0.69644563,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.613,118.497,-5.000],[0.00000000,0.73501553,-0.67805027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.777,126.613,-5.000],[0.00000000,0.75139213,-0.65985595,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.365,134.216,-5.000],[0.00000000,0.76305395,-0.64633480,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.465,137.918,-5.000],[0.00000000,0.76491710,-0.64412873,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.415,141.700,0.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[120.415,141.700,5.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[120.415,141.700,6.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[120.415,141.700,15.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_77()
    MoveL [[249.900,0.100,6.000],[0.00000000,0.52607032,-0.85044107,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,0.100,5.000],[0.00000000,0.52607032,-0.85044107,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,0.100,0.000],[0.00000000,0.52607032,-0.85044107,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[247.255,5.738,-3.892],[0.00000000,0.52941559,-0.84836262,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.477,7.331,-5.000],[0.00000000,0.53167350,-0.84694940,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.140,12.115,-5.000],[0.00000000,0.53843357,-0.84266796,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.868,18.380,-5.000],[0.00000000,0.54977479,-0.83531292,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.440,24.531,-5.000],[0.00000000,0.56111241,-0.82773961,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.856,30.568,-5.000],[0.00000000,0.57242611,-0.81995631,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.115,36.489,-5.000],[0.00000000,0.58369536,-0.81197274,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.219,42.295,-5.000],[0.00000000,0.59489962,-0.80380000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.168,47.983,-5.000],[0.00000000,0.60601857,-0.79545050,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.961,53.554,-5.000],[0.00000000,0.61703231,-0.78693782,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.601,59.007,-5.000],[0.00000000,0.62792153,-0.77827665,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.087,64.341,-5.000],[0.00000000,0.63866779,-0.76948259,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.419,69.556,-5.000],[0.00000000,0.64925358,-0.76057202,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.599,74.650,-5.000],[0.00000000,0.65966258,-0.75156189,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.033,76.217,-5.000],[0.00000000,0.66289464,-0.74871269,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.628,79.624,-1.989],[0.00000000,0.66987975,-0.74246961,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.317,81.813,0.000],[0.00000000,0.67492304,-0.73788813,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.317,81.813,5.000],[0.00000000,0.67492304,-0.73788813,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.317,81.813,6.000],[0.00000000,0.67492304,-0.73788813,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.317,81.813,15.000],[0.00000000,0.67492304,-0.73788813,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_78()
    MoveL [[192.317,81.813,6.000],[0.00000000,0.67492304,-0.73788813,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.317,81.813,5.000],[0.00000000,0.67492304,-0.73788813,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.317,81.813,0.000],[0.00000000,0.67492304,-0.73788813,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.505,84.478,-2.421],[0.00000000,0.67989144,-0.73331278,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.434,87.234,-5.000],[0.00000000,0.68561065,-0.72796843,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.232,89.210,-5.000],[0.00000000,0.68968549,-0.72410906,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.810,93.820,-5.000],[0.00000000,0.70158641,-0.71258438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.519,102.676,-5.000],[0.00000000,0.71761150,-0.69644364,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.638,111.044,-5.000],[0.00000000,0.73501756,-0.67804807,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.174,118.925,-5.000],[0.00000000,0.75139416,-0.65985363,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.129,126.320,-5.000],[0.00000000,0.76305495,-0.64633361,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.107,133.842,-5.000],[0.00000000,0.76555923,-0.64336542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.057,137.624,0.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[109.057,137.624,5.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[109.057,137.624,6.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[109.057,137.624,15.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_79()
    MoveL [[240.055,0.100,6.000],[0.00000000,0.53601998,-0.84420530,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[240.055,0.100,5.000],[0.00000000,0.53601998,-0.84420530,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[240.055,0.100,0.000],[0.00000000,0.53601998,-0.84420530,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[239.152,1.913,-1.266],[0.00000000,0.53438706,-0.84523989,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.529,7.281,-5.000],[0.00000000,0.53791289,-0.84300043,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[236.142,8.075,-5.000],[0.00000000,0.53843309,-0.84266827,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[232.982,14.125,-5.000],[0.00000000,0.54977437,-0.83531320,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.673,20.062,-5.000],[0.00000000,0.56111207,-0.82773984,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.214,25.887,-5.000],[0.00000000,0.57242584,-0.81995650,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.606,31.599,-5.000],[0.00000000,0.58369516,-0.81197288,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.848,37.198,-5.000],[0.00000000,0.59489949,-0.80380010,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.942,42.684,-5.000],[0.00000000,0.60601852,-0.79545054,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.886,48.056,-5.000],[0.00000000,0.61703233,-0.78693780,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.681,53.314,-5.000],[0.00000000,0.62792163,-0.77827657,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.328,58.458,-5.000],[0.00000000,0.63866795,-0.76948246,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.826,63.488,-5.000],[0.00000000,0.64925381,-0.76057182,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.175,68.403,-5.000],[0.00000000,0.65966287,-0.75156164,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.377,73.204,-5.000],[0.00000000,0.66988009,-0.74246930,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.431,77.890,-5.000],[0.00000000,0.67989183,-0.73331241,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.337,82.461,-5.000],[0.00000000,0.68968592,-0.72410864,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.096,86.917,-5.000],[0.00000000,0.70158764,-0.71258317,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.173,95.484,-5.000],[0.00000000,0.71761356,-0.69644151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.664,103.590,-5.000],[0.00000000,0.73501972,-0.67804573,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.570,111.237,-5.000],[0.00000000,0.75139632,-0.65985117,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.893,118.423,-5.000],[0.00000000,0.76305601,-0.64633236,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.094,127.435,-5.000],[0.00000000,0.76570575,-0.64319104,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.045,131.217,0.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[102.045,131.217,5.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[102.045,131.217,6.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[102.045,131.217,15.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_80()
    MoveL [[230.114,0.100,6.000],[0.00000000,0.53696609,-0.84360383,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.114,0.100,5.000],[0.00000000,0.53696609,-0.84360383,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.114,0.100,0.000],[0.00000000,0.53696609,-0.84360383,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.144,4.034,-2.750],[0.00000000,0.54053249,-0.84132314,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.477,7.225,-5.000],[0.00000000,0.54559478,-0.83804912,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.096,9.869,-5.000],[0.00000000,0.54977393,-0.83531349,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.906,15.593,-5.000],[0.00000000,0.56111169,-0.82774010,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.573,21.207,-5.000],[0.00000000,0.57242554,-0.81995671,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.097,26.709,-5.000],[0.00000000,0.58369494,-0.81197304,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.478,32.102,-5.000],[0.00000000,0.59489935,-0.80380020,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.716,37.385,-5.000],[0.00000000,0.60601846,-0.79545058,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.810,42.557,-5.000],[0.00000000,0.61703235,-0.78693779,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.761,47.621,-5.000],[0.00000000,0.62792173,-0.77827649,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.568,52.575,-5.000],[0.00000000,0.63866813,-0.76948231,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.232,57.420,-5.000],[0.00000000,0.64925406,-0.76057161,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.751,62.156,-5.000],[0.00000000,0.65966318,-0.75156136,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.126,66.783,-5.000],[0.00000000,0.66988047,-0.74246896,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.357,71.302,-5.000],[0.00000000,0.67989226,-0.73331202,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.442,75.712,-5.000],[0.00000000,0.68968639,-0.72410820,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.383,80.013,-5.000],[0.00000000,0.70158896,-0.71258188,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.828,88.292,-5.000],[0.00000000,0.71761577,-0.69643924,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.690,96.137,-5.000],[0.00000000,0.73502201,-0.67804325,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.967,103.549,-5.000],[0.00000000,0.75139861,-0.65984857,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.657,110.527,-5.000],[0.00000000,0.76305714,-0.64633103,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.858,119.538,-5.000],[0.00000000,0.76570608,-0.64319064,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.809,123.320,0.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[97.809,123.320,5.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.809,123.320,6.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.809,123.320,15.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_81()
    MoveL [[220.142,0.100,6.000],[0.00000000,0.54719493,-0.83700520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[220.142,0.100,5.000],[0.00000000,0.54719493,-0.83700520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[220.142,0.100,0.000],[0.00000000,0.54719493,-0.83700520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[217.210,5.614,-3.903],[0.00000000,0.55132062,-0.83429346,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.355,7.147,-5.000],[0.00000000,0.55405273,-0.83248158,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.139,11.124,-5.000],[0.00000000,0.56111129,-0.82774037,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.931,16.526,-5.000],[0.00000000,0.57242522,-0.81995693,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.588,21.819,-5.000],[0.00000000,0.58369470,-0.81197321,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.107,27.006,-5.000],[0.00000000,0.59489920,-0.80380031,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.490,32.085,-5.000],[0.00000000,0.60601840,-0.79545063,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.734,37.059,-5.000],[0.00000000,0.61703238,-0.78693777,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.841,41.927,-5.000],[0.00000000,0.62792184,-0.77827640,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.809,46.691,-5.000],[0.00000000,0.63866832,-0.76948215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.638,51.352,-5.000],[0.00000000,0.64925432,-0.76057138,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.327,55.908,-5.000],[0.00000000,0.65966352,-0.75156107,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.875,60.362,-5.000],[0.00000000,0.66988087,-0.74246860,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.282,64.714,-5.000],[0.00000000,0.67989271,-0.73331160,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.547,68.963,-5.000],[0.00000000,0.68968689,-0.72410772,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.669,73.110,-5.000],[0.00000000,0.70159037,-0.71258048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.482,81.100,-5.000],[0.00000000,0.71761813,-0.69643681,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.715,88.683,-5.000],[0.00000000,0.73502446,-0.67804059,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.363,95.861,-5.000],[0.00000000,0.75140104,-0.65984580,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.421,102.630,-5.000],[0.00000000,0.76305833,-0.64632962,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.398,110.153,-5.000],[0.00000000,0.76556035,-0.64336408,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.349,113.935,0.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[96.349,113.935,5.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.349,113.935,6.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.349,113.935,15.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_82()
    MoveL [[210.033,0.100,6.000],[0.00000000,0.55746706,-0.83019906,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.033,0.100,5.000],[0.00000000,0.55746706,-0.83019906,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.033,0.100,0.000],[0.00000000,0.55746706,-0.83019906,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[209.324,1.358,-0.903],[0.00000000,0.55645015,-0.83088100,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[206.372,6.655,-4.693],[0.00000000,0.56111085,-0.82774067,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[206.121,7.078,-5.000],[0.00000000,0.56203608,-0.82711272,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[203.290,11.845,-5.000],[0.00000000,0.57242487,-0.81995718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.078,16.930,-5.000],[0.00000000,0.58369444,-0.81197340,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.737,21.909,-5.000],[0.00000000,0.59489904,-0.80380043,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.264,26.786,-5.000],[0.00000000,0.60601833,-0.79545068,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.659,31.560,-5.000],[0.00000000,0.61703240,-0.78693774,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.921,36.234,-5.000],[0.00000000,0.62792196,-0.77827631,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.050,40.808,-5.000],[0.00000000,0.63866853,-0.76948198,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.044,45.284,-5.000],[0.00000000,0.64925461,-0.76057113,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.903,49.661,-5.000],[0.00000000,0.65966389,-0.75156075,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.625,53.941,-5.000],[0.00000000,0.66988130,-0.74246821,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.208,58.126,-5.000],[0.00000000,0.67989320,-0.73331114,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.652,62.214,-5.000],[0.00000000,0.68968743,-0.72410720,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.956,66.207,-5.000],[0.00000000,0.70159189,-0.71257899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.137,73.908,-5.000],[0.00000000,0.71762066,-0.69643420,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.741,81.230,-5.000],[0.00000000,0.73502708,-0.67803775,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.760,88.172,-5.000],[0.00000000,0.75140363,-0.65984284,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.185,94.734,-5.000],[0.00000000,0.76305960,-0.64632812,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.284,98.436,-5.000],[0.00000000,0.76491995,-0.64412535,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.234,102.218,0.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[99.234,102.218,5.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.234,102.218,6.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.234,102.218,15.000],[0.00000000,0.76681388,-0.64186952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_83()
    MoveL [[46.889,145.472,6.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.889,145.472,5.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.889,145.472,0.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.297,152.621,-5.000],[0.00000000,0.53572571,-0.84439207,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.782,159.618,-5.000],[0.00000000,0.53401778,-0.84547325,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.086,163.137,-5.000],[0.00000000,0.52407680,-0.85167101,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.460,166.790,-5.000],[0.00000000,0.50887715,-0.86083915,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.388,174.521,-5.000],[0.00000000,0.49010463,-0.87166361,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.519,182.843,-5.000],[0.00000000,0.47146333,-0.88188567,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.819,191.786,-5.000],[0.00000000,0.45553826,-0.89021620,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.268,201.373,-5.000],[0.00000000,0.44181492,-0.89710623,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.849,211.622,-5.000],[0.00000000,0.42989070,-0.90288094,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.554,222.548,-5.000],[0.00000000,0.41944947,-0.90777868,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.373,234.162,-5.000],[0.00000000,0.41024138,-0.91197698,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.053,242.008,-5.000],[0.00000000,0.40688430,-0.91347970,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.302,246.476,-2.169],[0.00000000,0.40497052,-0.91432974,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.740,249.900,0.000],[0.00000000,0.40402661,-0.91474723,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.740,249.900,5.000],[0.00000000,0.40402661,-0.91474723,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.740,249.900,6.000],[0.00000000,0.40402661,-0.91474723,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.740,249.900,15.000],[0.00000000,0.40402661,-0.91474723,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_84()
    MoveL [[58.524,142.273,6.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.524,142.273,5.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.524,142.273,0.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[54.932,149.422,-5.000],[0.00000000,0.53631306,-0.84401914,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.789,163.641,-5.000],[0.00000000,0.53401233,-0.84547669,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.218,166.901,-5.000],[0.00000000,0.52406696,-0.85167707,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.698,170.316,-5.000],[0.00000000,0.50886033,-0.86084910,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.794,177.627,-5.000],[0.00000000,0.49008409,-0.87167516,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.048,185.591,-5.000],[0.00000000,0.47145011,-0.88189273,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.441,194.228,-5.000],[0.00000000,0.45552964,-0.89022061,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.960,203.550,-5.000],[0.00000000,0.44180920,-0.89710904,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.596,213.568,-5.000],[0.00000000,0.42988684,-0.90288277,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.343,224.293,-5.000],[0.00000000,0.41944682,-0.90777991,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.195,235.730,-5.000],[0.00000000,0.41023954,-0.91197781,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.139,242.010,-5.000],[0.00000000,0.40789209,-0.91303015,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.151,247.885,-1.277],[0.00000000,0.40569388,-0.91400901,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.814,249.900,0.000],[0.00000000,0.40547527,-0.91410601,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.814,249.900,5.000],[0.00000000,0.40547527,-0.91410601,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.814,249.900,6.000],[0.00000000,0.40547527,-0.91410601,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.814,249.900,15.000],[0.00000000,0.40547527,-0.91410601,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_85()
    MoveL [[67.945,143.481,6.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[67.945,143.481,5.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[67.945,143.481,0.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[64.354,150.629,-5.000],[0.00000000,0.53644570,-0.84393484,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.796,167.664,-5.000],[0.00000000,0.53400593,-0.84548073,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.350,170.665,-5.000],[0.00000000,0.52405552,-0.85168410,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.936,173.843,-5.000],[0.00000000,0.50884133,-0.86086033,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.199,180.732,-5.000],[0.00000000,0.49006126,-0.87168800,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.577,188.339,-5.000],[0.00000000,0.47143575,-0.88190041,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.063,196.669,-5.000],[0.00000000,0.45552044,-0.89022532,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.653,205.727,-5.000],[0.00000000,0.44180318,-0.89711201,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.343,215.515,-5.000],[0.00000000,0.42988282,-0.90288469,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.132,226.038,-5.000],[0.00000000,0.41944408,-0.90778117,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.018,237.297,-5.000],[0.00000000,0.41023763,-0.91197867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.225,242.013,-5.000],[0.00000000,0.41005502,-0.91206079,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.000,249.295,-0.385],[0.00000000,0.40977295,-0.91218755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[33.888,249.900,0.000],[0.00000000,0.41362769,-0.91044612,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.888,249.900,5.000],[0.00000000,0.41362769,-0.91044612,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.888,249.900,6.000],[0.00000000,0.41362769,-0.91044612,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.888,249.900,15.000],[0.00000000,0.41362769,-0.91044612,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_86()
    MoveL [[75.953,147.503,6.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[75.953,147.503,5.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[75.953,147.503,0.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[72.361,154.652,-5.000],[0.00000000,0.53644346,-0.84393626,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.804,171.686,-5.000],[0.00000000,0.53399834,-0.84548553,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.482,174.429,-5.000],[0.00000000,0.52404206,-0.85169239,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.174,177.369,-5.000],[0.00000000,0.50881970,-0.86087311,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.605,183.838,-5.000],[0.00000000,0.49003573,-0.87170235,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.106,191.087,-5.000],[0.00000000,0.47142010,-0.88190878,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.685,199.111,-5.000],[0.00000000,0.45551059,-0.89023036,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.346,207.903,-5.000],[0.00000000,0.44179682,-0.89711514,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.090,217.462,-5.000],[0.00000000,0.42987862,-0.90288669,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.922,227.783,-5.000],[0.00000000,0.41944124,-0.90778249,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.841,238.865,-5.000],[0.00000000,0.41057349,-0.91182751,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.307,242.013,-5.000],[0.00000000,0.40943684,-0.91233847,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.968,249.900,0.000],[0.00000000,0.40658629,-0.91361238,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.968,249.900,5.000],[0.00000000,0.40658629,-0.91361238,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.968,249.900,6.000],[0.00000000,0.40658629,-0.91361238,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.968,249.900,15.000],[0.00000000,0.40658629,-0.91361238,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_87()
    MoveL [[82.546,154.341,6.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.546,154.341,5.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.546,154.341,0.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[78.954,161.490,-5.000],[0.00000000,0.53630532,-0.84402405,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.811,175.709,-5.000],[0.00000000,0.53398916,-0.84549132,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.614,178.193,-5.000],[0.00000000,0.52402598,-0.85170228,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.412,180.895,-5.000],[0.00000000,0.50879484,-0.86088780,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.010,186.944,-5.000],[0.00000000,0.49000699,-0.87171850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.636,193.836,-5.000],[0.00000000,0.47140297,-0.88191793,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.307,201.552,-5.000],[0.00000000,0.45550003,-0.89023577,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.038,210.080,-5.000],[0.00000000,0.44179010,-0.89711844,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.837,219.408,-5.000],[0.00000000,0.42987422,-0.90288878,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.711,229.528,-5.000],[0.00000000,0.41943830,-0.90778385,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.664,240.432,-5.000],[0.00000000,0.41062737,-0.91180325,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[53.395,242.013,-5.000],[0.00000000,0.40997152,-0.91209833,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[52.055,249.900,0.000],[0.00000000,0.40669665,-0.91356326,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[52.055,249.900,5.000],[0.00000000,0.40669665,-0.91356326,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.055,249.900,6.000],[0.00000000,0.40669665,-0.91356326,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.055,249.900,15.000],[0.00000000,0.40669665,-0.91356326,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_88()
    MoveL [[86.925,165.586,6.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.925,165.586,5.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.925,165.586,0.000],[0.00000000,0.53746824,-0.84328399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[83.334,172.734,-5.000],[0.00000000,0.53570556,-0.84440485,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.818,179.732,-5.000],[0.00000000,0.53397785,-0.84549847,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.746,181.957,-5.000],[0.00000000,0.52400644,-0.85171430,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.650,184.422,-5.000],[0.00000000,0.50876597,-0.86090487,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.416,190.050,-5.000],[0.00000000,0.48997438,-0.87173684,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.165,196.584,-5.000],[0.00000000,0.47138413,-0.88192800,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.929,203.994,-5.000],[0.00000000,0.45548866,-0.89024158,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.731,212.257,-5.000],[0.00000000,0.44178299,-0.89712195,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.584,221.355,-5.000],[0.00000000,0.42986962,-0.90289097,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.500,231.273,-5.000],[0.00000000,0.41943524,-0.90778526,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.487,242.000,-5.000],[0.00000000,0.41070335,-0.91176903,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[62.484,242.014,-5.000],[0.00000000,0.41069651,-0.91177211,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[61.141,249.900,0.000],[0.00000000,0.40685138,-0.91349437,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[61.141,249.900,5.000],[0.00000000,0.40685138,-0.91349437,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.141,249.900,6.000],[0.00000000,0.40685138,-0.91349437,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.141,249.900,15.000],[0.00000000,0.40685138,-0.91349437,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_89()
    MoveL [[147.453,245.764,6.000],[0.00000000,0.75196269,-0.65920567,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[147.453,245.764,5.000],[0.00000000,0.75196269,-0.65920567,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[147.453,245.764,0.000],[0.00000000,0.75196269,-0.65920567,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[141.882,240.022,-5.000],[0.00000000,0.75196269,-0.65920567,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.945,235.964,-5.000],[0.00000000,0.75196269,-0.65920567,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.430,234.402,-5.000],[0.00000000,0.73649545,-0.67644250,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[135.603,233.694,-5.000],[0.00000000,0.72535624,-0.68837368,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[134.776,232.986,-5.000],[0.00000000,0.71406238,-0.70008208,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[133.123,231.571,-5.000],[0.00000000,0.71364491,-0.70050763,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.868,228.584,-5.000],[0.00000000,0.71313336,-0.70102839,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.665,225.438,-5.000],[0.00000000,0.71292753,-0.70123772,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.517,222.131,-5.000],[0.00000000,0.71294137,-0.70122365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.425,218.660,-5.000],[0.00000000,0.71310297,-0.70105931,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.391,215.024,-5.000],[0.00000000,0.71335198,-0.70080593,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.417,211.222,-5.000],[0.00000000,0.71363769,-0.70051499,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.505,207.251,-5.000],[0.00000000,0.71391759,-0.70022973,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.658,203.111,-5.000],[0.00000000,0.71415613,-0.69998645,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.877,198.801,-5.000],[0.00000000,0.71678133,-0.69729802,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.200,194.236,-5.000],[0.00000000,0.71444711,-0.69968945,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.523,189.671,-5.000],[0.00000000,0.71426111,-0.69987933,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.097,184.967,-5.000],[0.00000000,0.71461605,-0.69951690,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[97.992,184.765,-5.000],[0.00000000,0.71422634,-0.69991480,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[95.461,179.859,-5.000],[0.00000000,0.72405580,-0.68974140,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.339,176.932,-5.000],[0.00000000,0.73474318,-0.67834538,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.485,174.704,-3.509],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.475,169.463,0.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[91.475,169.463,5.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.475,169.463,6.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.475,169.463,15.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_90()
    MoveL [[139.077,249.900,6.000],[0.00000000,0.75019020,-0.66122210,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.077,249.900,5.000],[0.00000000,0.75019020,-0.66122210,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.077,249.900,0.000],[0.00000000,0.75019020,-0.66122210,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.476,244.188,-5.000],[0.00000000,0.74614126,-0.66578766,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.998,240.641,-5.000],[0.00000000,0.74361308,-0.66861019,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.628,237.466,-5.000],[0.00000000,0.72999555,-0.68345190,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.329,234.141,-5.000],[0.00000000,0.72918349,-0.68431823,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.101,230.665,-5.000],[0.00000000,0.72865740,-0.68487838,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.944,227.035,-5.000],[0.00000000,0.72833733,-0.68521875,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.859,223.251,-5.000],[0.00000000,0.72815662,-0.68541078,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.849,219.311,-5.000],[0.00000000,0.72805942,-0.68551403,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.914,215.215,-5.000],[0.00000000,0.72799879,-0.68557841,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.055,210.961,-5.000],[0.00000000,0.72793533,-0.68564579,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.273,206.549,-5.000],[0.00000000,0.72783599,-0.68575125,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.571,201.980,-5.000],[0.00000000,0.72999939,-0.68344779,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.408,192.365,-5.000],[0.00000000,0.72697685,-0.68666197,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.992,187.240,-5.000],[0.00000000,0.72663509,-0.68702362,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.577,182.115,-5.000],[0.00000000,0.73019759,-0.68323603,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.548,176.825,-5.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.419,173.882,-5.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.555,166.412,0.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[83.555,166.412,5.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.555,166.412,6.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.555,166.412,15.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_91()
    MoveL [[126.592,249.900,6.000],[0.00000000,0.74656945,-0.66530749,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.592,249.900,5.000],[0.00000000,0.74656945,-0.66530749,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.592,249.900,0.000],[0.00000000,0.74656945,-0.66530749,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[123.566,246.880,-2.672],[0.00000000,0.74882612,-0.66276651,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.965,244.214,-5.000],[0.00000000,0.74525410,-0.66678056,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[120.134,243.362,-5.000],[0.00000000,0.74417547,-0.66798418,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[116.791,239.699,-5.000],[0.00000000,0.74319215,-0.66907804,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.536,235.891,-5.000],[0.00000000,0.74247579,-0.66987290,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.370,231.939,-5.000],[0.00000000,0.74195055,-0.67045461,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.294,227.841,-5.000],[0.00000000,0.74155343,-0.67089382,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.307,223.597,-5.000],[0.00000000,0.74123175,-0.67124920,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.410,219.207,-5.000],[0.00000000,0.74094139,-0.67156970,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.604,214.671,-5.000],[0.00000000,0.74064534,-0.67189619,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.889,209.988,-5.000],[0.00000000,0.74031261,-0.67226278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.265,205.159,-5.000],[0.00000000,0.74213712,-0.67024809,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.293,195.059,-5.000],[0.00000000,0.73876146,-0.67396699,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.692,184.372,-5.000],[0.00000000,0.73597127,-0.67701277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.742,174.070,-5.000],[0.00000000,0.73991611,-0.67269915,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.877,166.600,0.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[76.877,166.600,5.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.877,166.600,6.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.877,166.600,15.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_92()
    MoveL [[114.312,249.900,6.000],[0.00000000,0.72926307,-0.68423342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[114.312,249.900,5.000],[0.00000000,0.72926307,-0.68423342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[114.312,249.900,0.000],[0.00000000,0.72926307,-0.68423342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[113.976,249.578,-0.291],[0.00000000,0.72805401,-0.68551977,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[113.640,249.257,-0.581],[0.00000000,0.74461304,-0.66749638,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[113.339,248.902,-0.872],[0.00000000,0.76081861,-0.64896459,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[110.252,245.256,-3.858],[0.00000000,0.75547207,-0.65518086,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.117,243.824,-5.000],[0.00000000,0.75514451,-0.65555836,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.971,241.118,-5.000],[0.00000000,0.75465957,-0.65611655,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.796,236.843,-5.000],[0.00000000,0.75402410,-0.65684675,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.728,232.431,-5.000],[0.00000000,0.75350502,-0.65744216,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.764,227.884,-5.000],[0.00000000,0.75305178,-0.65796126,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.906,223.200,-5.000],[0.00000000,0.75262217,-0.65845263,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.153,218.381,-5.000],[0.00000000,0.75218089,-0.65895668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.504,213.427,-5.000],[0.00000000,0.75169847,-0.65950695,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.959,208.338,-5.000],[0.00000000,0.75328476,-0.65769451,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.178,197.753,-5.000],[0.00000000,0.74967990,-0.66180061,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.808,186.628,-5.000],[0.00000000,0.74139576,-0.67106805,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.857,176.326,-5.000],[0.00000000,0.74218728,-0.67019255,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.993,168.857,0.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[70.993,168.857,5.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.993,168.857,6.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.993,168.857,15.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_93()
    MoveL [[103.112,249.900,6.000],[0.00000000,0.76512045,-0.64388718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.112,249.900,5.000],[0.00000000,0.76512045,-0.64388718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.112,249.900,0.000],[0.00000000,0.76512045,-0.64388718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.406,246.345,-2.792],[0.00000000,0.76329854,-0.64604593,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.395,243.440,-5.000],[0.00000000,0.76418695,-0.64499481,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.223,241.747,-5.000],[0.00000000,0.76476844,-0.64430523,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.162,237.022,-5.000],[0.00000000,0.76419744,-0.64498238,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.222,232.170,-5.000],[0.00000000,0.76368272,-0.64559174,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.403,227.193,-5.000],[0.00000000,0.76318325,-0.64618212,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.702,222.092,-5.000],[0.00000000,0.76266480,-0.64679394,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.119,216.866,-5.000],[0.00000000,0.76209892,-0.64746060,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.653,211.516,-5.000],[0.00000000,0.76352860,-0.64577402,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.063,200.447,-5.000],[0.00000000,0.75979617,-0.65016135,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.923,188.885,-5.000],[0.00000000,0.74649065,-0.66539591,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.766,180.652,-5.000],[0.00000000,0.74453777,-0.66758034,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.902,173.182,0.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[65.902,173.182,5.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.902,173.182,6.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.902,173.182,15.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_94()
    MoveL [[92.822,249.900,6.000],[0.00000000,0.77220466,-0.63537388,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.822,249.900,5.000],[0.00000000,0.77220466,-0.63537388,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.822,249.900,0.000],[0.00000000,0.77220466,-0.63537388,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[90.649,246.651,-2.443],[0.00000000,0.77215660,-0.63543229,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.529,243.152,-5.000],[0.00000000,0.77326128,-0.63408753,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[87.596,241.612,-5.000],[0.00000000,0.77379258,-0.63343906,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[84.680,236.457,-5.000],[0.00000000,0.77326863,-0.63407857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.899,231.186,-5.000],[0.00000000,0.77275187,-0.63470824,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.251,225.802,-5.000],[0.00000000,0.77220868,-0.63536899,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.735,220.305,-5.000],[0.00000000,0.77161116,-0.63609450,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.347,214.695,-5.000],[0.00000000,0.77294967,-0.63446734,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.948,203.141,-5.000],[0.00000000,0.76917210,-0.63904169,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.994,197.141,-5.000],[0.00000000,0.76023213,-0.64965153,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.039,191.141,-5.000],[0.00000000,0.75127566,-0.65998855,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.917,188.215,-5.000],[0.00000000,0.74889119,-0.66269298,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.052,180.746,0.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[62.052,180.746,5.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.052,180.746,6.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.052,180.746,15.000],[0.00000000,0.74276052,-0.66955718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_95()
    MoveL [[115.195,204.407,6.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.195,204.407,5.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.195,204.407,0.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[109.129,199.191,-5.000],[0.00000000,0.98939460,-0.14525261,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.119,195.744,-5.000],[0.00000000,0.98968738,-0.14324418,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.559,193.451,-5.000],[0.00000000,0.99172593,-0.12837320,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.023,190.991,-5.000],[0.00000000,0.99403444,-0.10906668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.511,188.361,-5.000],[0.00000000,0.99589901,-0.09047189,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.025,185.560,-5.000],[0.00000000,0.99736074,-0.07260548,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.566,182.585,-5.000],[0.00000000,0.99846012,-0.05547417,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.136,179.435,-5.000],[0.00000000,0.99923623,-0.03907622,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.735,176.109,-5.000],[0.00000000,0.99972612,-0.02340281,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.366,172.605,-5.000],[0.00000000,0.99996439,-0.00843942,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.031,168.922,-5.000],[0.00000000,0.99998299,0.00583293,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.730,165.061,-5.000],[0.00000000,0.99974356,0.02264553,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.239,156.800,-5.000],[0.00000000,0.99900782,0.04453504,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.904,147.822,-5.000],[0.00000000,0.99771965,0.06749442,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.736,138.126,-5.000],[0.00000000,0.99609272,0.08831362,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.743,127.715,-5.000],[0.00000000,0.99423674,0.10720688,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.932,116.590,-5.000],[0.00000000,0.99272835,0.12037615,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.302,111.560,-5.000],[0.00000000,0.99252519,0.12203990,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.838,103.949,0.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[55.838,103.949,5.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.838,103.949,6.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.838,103.949,15.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_96()
    MoveL [[113.235,215.020,6.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[113.235,215.020,5.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[113.235,215.020,0.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[107.169,209.804,-5.000],[0.00000000,0.98926444,-0.14613646,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.040,202.815,-5.000],[0.00000000,0.98968663,-0.14324937,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.199,200.270,-5.000],[0.00000000,0.99172461,-0.12838340,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.403,197.558,-5.000],[0.00000000,0.99403337,-0.10907642,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.651,194.676,-5.000],[0.00000000,0.99589818,-0.09048105,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.943,191.625,-5.000],[0.00000000,0.99736012,-0.07261396,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.280,188.404,-5.000],[0.00000000,0.99845969,-0.05548194,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.662,185.011,-5.000],[0.00000000,0.99923596,-0.03908327,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.090,181.448,-5.000],[0.00000000,0.99972597,-0.02340915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.565,177.713,-5.000],[0.00000000,0.99996434,-0.00844509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.087,173.805,-5.000],[0.00000000,0.99998302,0.00582788,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.656,169.726,-5.000],[0.00000000,0.99974379,0.02263529,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.939,161.051,-5.000],[0.00000000,0.99900845,0.04452108,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.418,151.687,-5.000],[0.00000000,0.99772038,0.06748365,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.096,141.634,-5.000],[0.00000000,0.99609345,0.08830534,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.976,130.892,-5.000],[0.00000000,0.99423742,0.10720052,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.061,119.463,-5.000],[0.00000000,0.99272869,0.12037339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.757,109.264,-5.000],[0.00000000,0.99243526,0.12276910,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.292,101.653,0.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[45.292,101.653,5.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.292,101.653,6.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.292,101.653,15.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_97()
    MoveL [[107.156,222.090,6.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[107.156,222.090,5.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[107.156,222.090,0.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[101.090,216.875,-5.000],[0.00000000,0.98926417,-0.14613828,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.960,209.885,-5.000],[0.00000000,0.98968601,-0.14325363,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.840,207.090,-5.000],[0.00000000,0.99172352,-0.12839182,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.783,204.125,-5.000],[0.00000000,0.99403247,-0.10908456,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.790,200.991,-5.000],[0.00000000,0.99589748,-0.09048877,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.860,197.690,-5.000],[0.00000000,0.99735959,-0.07262120,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.993,194.222,-5.000],[0.00000000,0.99845932,-0.05548864,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.188,190.588,-5.000],[0.00000000,0.99923572,-0.03908940,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.445,186.787,-5.000],[0.00000000,0.99972584,-0.02341473,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.764,182.821,-5.000],[0.00000000,0.99996430,-0.00845012,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.143,178.689,-5.000],[0.00000000,0.99998304,0.00582337,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.582,174.392,-5.000],[0.00000000,0.99974400,0.02262601,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.640,165.302,-5.000],[0.00000000,0.99900901,0.04450833,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.932,155.552,-5.000],[0.00000000,0.99772105,0.06747369,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.456,145.142,-5.000],[0.00000000,0.99609414,0.08829761,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.210,134.070,-5.000],[0.00000000,0.99423807,0.10719453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.189,122.337,-5.000],[0.00000000,0.99272900,0.12037077,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.886,112.137,-5.000],[0.00000000,0.99243540,0.12276799,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.421,104.526,0.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.421,104.526,5.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.421,104.526,6.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.421,104.526,15.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_98()
    MoveL [[96.957,225.619,6.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.957,225.619,5.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.957,225.619,0.000],[0.00000000,0.98894392,-0.14829000,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[90.891,220.404,-5.000],[0.00000000,0.98939345,-0.14526044,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.881,216.956,-5.000],[0.00000000,0.98968549,-0.14325719,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.480,213.909,-5.000],[0.00000000,0.99172260,-0.12839889,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.163,210.692,-5.000],[0.00000000,0.99403172,-0.10909144,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.929,207.307,-5.000],[0.00000000,0.99589688,-0.09049538,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.777,203.755,-5.000],[0.00000000,0.99735914,-0.07262744,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.706,200.041,-5.000],[0.00000000,0.99845899,-0.05549447,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.714,196.164,-5.000],[0.00000000,0.99923551,-0.03909480,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.800,192.126,-5.000],[0.00000000,0.99972572,-0.02341967,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.962,187.928,-5.000],[0.00000000,0.99996426,-0.00845462,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.199,183.572,-5.000],[0.00000000,0.99998307,0.00581931,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.508,179.057,-5.000],[0.00000000,0.99974419,0.02261755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.340,169.553,-5.000],[0.00000000,0.99900953,0.04449662,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.446,159.417,-5.000],[0.00000000,0.99772168,0.06746444,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.816,148.649,-5.000],[0.00000000,0.99609478,0.08829035,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.443,137.248,-5.000],[0.00000000,0.99423868,0.10718886,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.318,125.210,-5.000],[0.00000000,0.99272931,0.12036829,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.689,120.179,-5.000],[0.00000000,0.99252578,0.12203517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.224,112.568,0.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.224,112.568,5.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.224,112.568,6.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.224,112.568,15.000],[0.00000000,0.99221254,0.12455633,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_99()
    MoveL [[93.273,13.313,6.000],[0.00000000,0.99294240,0.11859762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[93.273,13.313,5.000],[0.00000000,0.99294240,0.11859762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[93.273,13.313,0.000],[0.00000000,0.99294240,0.11859762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[99.353,18.512,-5.000],[0.00000000,0.99294240,0.11859762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[99.870,18.954,-5.000],[0.00000000,0.99294240,0.11859762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[101.735,20.549,-5.000],[0.00000000,0.99040447,0.13819905,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.468,22.286,-5.000],[0.00000000,0.98813881,0.15356329,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.201,24.023,-5.000],[0.00000000,0.98747624,0.15776780,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.574,27.643,-5.000],[0.00000000,0.98613420,0.16594981,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.855,31.409,-5.000],[0.00000000,0.98479769,0.17370524,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.048,35.323,-5.000],[0.00000000,0.98348207,0.18100557,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.151,39.387,-5.000],[0.00000000,0.98220227,0.18782626,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.168,43.603,-5.000],[0.00000000,0.98097254,0.19414655,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.098,47.972,-5.000],[0.00000000,0.97980627,0.19994919,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.942,52.496,-5.000],[0.00000000,0.97871585,0.20522007,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.701,57.177,-5.000],[0.00000000,0.97771258,0.20994786,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.376,62.015,-5.000],[0.00000000,0.97680659,0.21412355,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.965,67.013,-5.000],[0.00000000,0.97600681,0.21773999,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.470,72.172,-5.000],[0.00000000,0.97463911,0.22378251,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.225,82.977,-5.000],[0.00000000,0.97435035,0.22503644,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.640,94.439,-5.000],[0.00000000,0.97386711,0.22711859,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.711,106.565,-5.000],[0.00000000,0.97393114,0.22684386,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.436,119.361,-5.000],[0.00000000,0.97455639,0.22414244,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.811,132.831,-5.000],[0.00000000,0.97891521,0.20426701,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.902,140.378,-5.000],[0.00000000,0.97953667,0.20126579,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.038,148.088,0.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[162.038,148.088,5.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.038,148.088,6.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.038,148.088,15.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_100()
    MoveL [[93.049,4.829,6.000],[0.00000000,0.99294240,0.11859762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[93.049,4.829,5.000],[0.00000000,0.99294240,0.11859762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[93.049,4.829,0.000],[0.00000000,0.99294240,0.11859762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[99.129,10.028,-5.000],[0.00000000,0.99294240,0.11859762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.884,14.095,-5.000],[0.00000000,0.99294240,0.11859762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.831,15.759,-5.000],[0.00000000,0.99128873,0.13170673,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.687,17.525,-5.000],[0.00000000,0.99006629,0.14060138,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.543,19.290,-5.000],[0.00000000,0.98945094,0.14486836,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.160,22.975,-5.000],[0.00000000,0.98819738,0.15318599,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.684,26.814,-5.000],[0.00000000,0.98693859,0.16109692,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.115,30.810,-5.000],[0.00000000,0.98568964,0.16857027,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.455,34.963,-5.000],[0.00000000,0.98446534,0.17557901,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.703,39.274,-5.000],[0.00000000,0.98328003,0.18209992,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.862,43.744,-5.000],[0.00000000,0.98214734,0.18811328,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.929,48.374,-5.000],[0.00000000,0.98108002,0.19360266,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.908,53.165,-5.000],[0.00000000,0.98008984,0.19855453,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.796,58.118,-5.000],[0.00000000,0.97918747,0.20295790,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.595,63.234,-5.000],[0.00000000,0.97838243,0.20680381,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.304,68.513,-5.000],[0.00000000,0.97702219,0.21313762,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.455,79.565,-5.000],[0.00000000,0.97666223,0.21478102,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.246,91.280,-5.000],[0.00000000,0.97610389,0.21730439,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.676,103.662,-5.000],[0.00000000,0.97607095,0.21745232,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.744,116.714,-5.000],[0.00000000,0.97658071,0.21515140,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.447,130.439,-5.000],[0.00000000,0.97982578,0.19985354,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.695,145.774,-5.000],[0.00000000,0.98004985,0.19875182,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.831,153.483,0.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[172.831,153.483,5.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.831,153.483,6.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.831,153.483,15.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_101()
    MoveL [[97.100,0.100,6.000],[0.00000000,0.99320790,0.11635320,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.100,0.100,5.000],[0.00000000,0.99320790,0.11635320,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.100,0.100,0.000],[0.00000000,0.99320790,0.11635320,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[103.203,5.272,-5.000],[0.00000000,0.99273932,0.12028564,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.927,10.970,-5.000],[0.00000000,0.99220509,0.12461567,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.885,14.557,-5.000],[0.00000000,0.99111700,0.13299283,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.746,18.307,-5.000],[0.00000000,0.98994853,0.14142808,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.512,22.220,-5.000],[0.00000000,0.98876603,0.14947156,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.183,26.297,-5.000],[0.00000000,0.98758418,0.15709069,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.758,30.539,-5.000],[0.00000000,0.98641763,0.16425671,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.239,34.945,-5.000],[0.00000000,0.98528064,0.17094459,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.625,39.516,-5.000],[0.00000000,0.98418694,0.17713290,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.917,44.252,-5.000],[0.00000000,0.98314946,0.18280353,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.114,49.154,-5.000],[0.00000000,0.98218025,0.18794139,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.217,54.221,-5.000],[0.00000000,0.98129030,0.19253400,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.225,59.454,-5.000],[0.00000000,0.98048957,0.19657110,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.139,64.854,-5.000],[0.00000000,0.97914791,0.20314866,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.684,76.154,-5.000],[0.00000000,0.97873700,0.20511919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.852,88.121,-5.000],[0.00000000,0.97812532,0.20801646,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.641,100.759,-5.000],[0.00000000,0.97801686,0.20852583,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.051,114.067,-5.000],[0.00000000,0.97843169,0.20657063,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.082,128.046,-5.000],[0.00000000,0.98067632,0.19563729,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.172,146.417,-5.000],[0.00000000,0.98031476,0.19744107,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.308,154.127,0.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[182.308,154.127,5.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.308,154.127,6.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.308,154.127,15.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_102()
    MoveL [[106.797,0.100,6.000],[0.00000000,0.99341155,0.11460144,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.797,0.100,5.000],[0.00000000,0.99341155,0.11460144,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.797,0.100,0.000],[0.00000000,0.99341155,0.11460144,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[112.918,5.250,-5.000],[0.00000000,0.99305137,0.11768167,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[114.023,6.180,-5.000],[0.00000000,0.99298534,0.11823757,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[118.226,9.823,-5.000],[0.00000000,0.99252547,0.12203768,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.332,13.639,-5.000],[0.00000000,0.99143843,0.13057504,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.340,17.626,-5.000],[0.00000000,0.99033003,0.13873149,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.250,21.785,-5.000],[0.00000000,0.98921463,0.14647329,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.062,26.115,-5.000],[0.00000000,0.98810659,0.15377047,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.775,30.616,-5.000],[0.00000000,0.98702009,0.16059680,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.389,35.288,-5.000],[0.00000000,0.98596880,0.16692967,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.904,40.130,-5.000],[0.00000000,0.98496573,0.17274984,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.320,45.142,-5.000],[0.00000000,0.98402305,0.17804110,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.637,50.324,-5.000],[0.00000000,0.98315198,0.18278999,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.855,55.675,-5.000],[0.00000000,0.98236271,0.18698529,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.974,61.195,-5.000],[0.00000000,0.98104789,0.19376541,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.914,72.742,-5.000],[0.00000000,0.98060217,0.19600865,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.458,84.962,-5.000],[0.00000000,0.97995467,0.19922057,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.606,97.855,-5.000],[0.00000000,0.97978836,0.20003693,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.359,111.419,-5.000],[0.00000000,0.98012554,0.19837823,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.718,125.654,-5.000],[0.00000000,0.98147159,0.19160774,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.808,144.025,-5.000],[0.00000000,0.98055375,0.19625069,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.944,151.734,0.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.944,151.734,5.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.944,151.734,6.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.944,151.734,15.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_103()
    MoveL [[116.493,0.100,6.000],[0.00000000,0.99494728,0.10039875,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.493,0.100,5.000],[0.00000000,0.99494728,0.10039875,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.493,0.100,0.000],[0.00000000,0.99494728,0.10039875,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[118.119,1.391,-1.297],[0.00000000,0.99436027,0.10605496,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.568,5.090,-4.914],[0.00000000,0.99371827,0.11191067,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[122.671,5.182,-5.000],[0.00000000,0.99369517,0.11211559,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[126.919,8.971,-5.000],[0.00000000,0.99270886,0.12053680,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.169,13.032,-5.000],[0.00000000,0.99167195,0.12878953,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.318,17.272,-5.000],[0.00000000,0.99062155,0.13663437,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.365,21.691,-5.000],[0.00000000,0.98957178,0.14404058,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.310,26.287,-5.000],[0.00000000,0.98853664,0.15098119,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.153,31.060,-5.000],[0.00000000,0.98752970,0.15743283,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.891,36.008,-5.000],[0.00000000,0.98656395,0.16337553,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.526,41.130,-5.000],[0.00000000,0.98565162,0.16879241,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.058,46.426,-5.000],[0.00000000,0.98480402,0.17366933,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.485,51.895,-5.000],[0.00000000,0.98403149,0.17799446,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.808,57.536,-5.000],[0.00000000,0.98274954,0.18494148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.143,69.330,-5.000],[0.00000000,0.98228177,0.18741004,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.064,81.804,-5.000],[0.00000000,0.98161250,0.19088452,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.571,94.952,-5.000],[0.00000000,0.98140284,0.19195954,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.667,108.772,-5.000],[0.00000000,0.98167686,0.19055324,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.353,123.261,-5.000],[0.00000000,0.98221592,0.18775487,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.602,138.596,-5.000],[0.00000000,0.98086153,0.19470658,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.738,146.306,0.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[198.738,146.306,5.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.738,146.306,6.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.738,146.306,15.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_104()
    MoveL [[126.465,0.100,6.000],[0.00000000,0.99982691,0.01860517,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.465,0.100,5.000],[0.00000000,0.99982691,0.01860517,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.465,0.100,0.000],[0.00000000,0.99982691,0.01860517,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[126.688,0.228,-0.161],[0.00000000,0.99983435,0.01820066,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[126.799,0.293,-0.241],[0.00000000,0.99914277,0.04139723,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[126.910,0.357,-0.322],[0.00000000,0.99791309,0.06457146,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[127.008,0.440,-0.402],[0.00000000,0.99614410,0.08773216,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[127.106,0.524,-0.482],[0.00000000,0.99383765,0.11084548,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[131.505,4.303,-4.107],[0.00000000,0.99379433,0.11123323,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[132.556,5.270,-5.000],[0.00000000,0.99357309,0.11319239,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[135.997,8.437,-5.000],[0.00000000,0.99282601,0.11956800,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.386,12.759,-5.000],[0.00000000,0.99183867,0.12749922,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.669,17.267,-5.000],[0.00000000,0.99084618,0.13499572,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.846,21.958,-5.000],[0.00000000,0.98986234,0.14203011,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.916,26.831,-5.000],[0.00000000,0.98890060,0.14857864,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.879,31.885,-5.000],[0.00000000,0.98797387,0.15462093,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.733,37.119,-5.000],[0.00000000,0.98709436,0.16013973,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.478,42.529,-5.000],[0.00000000,0.98627340,0.16512050,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.115,48.116,-5.000],[0.00000000,0.98552140,0.16955107,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.643,53.877,-5.000],[0.00000000,0.98427657,0.17663420,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.373,65.918,-5.000],[0.00000000,0.98379684,0.17928684,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.670,78.645,-5.000],[0.00000000,0.98311698,0.18297817,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.536,92.049,-5.000],[0.00000000,0.98287584,0.18426904,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.974,106.125,-5.000],[0.00000000,0.98309882,0.18307567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.057,115.188,-5.000],[0.00000000,0.98384693,0.17901176,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.989,120.869,-5.000],[0.00000000,0.98291330,0.18406914,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.591,126.651,-5.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[203.080,128.415,-5.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[205.216,136.125,0.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[205.216,136.125,5.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.216,136.125,6.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.216,136.125,15.000],[0.00000000,0.98016204,0.19819784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_105()
    MoveL [[171.297,121.360,6.000],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.297,121.360,5.000],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.297,121.360,0.000],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[175.186,121.099,-2.436],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.075,120.837,-4.872],[0.00000000,0.98646723,0.16395853,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[179.280,120.836,-5.000],[0.00000000,0.98624398,0.16529611,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[182.973,120.810,-5.000],[0.00000000,0.98189312,0.18943574,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.819,120.754,-5.000],[0.00000000,0.97739680,0.21141310,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.305,120.721,-5.000],[0.00000000,0.97362442,0.22815672,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.791,120.687,-5.000],[0.00000000,0.96949343,0.24511731,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.893,120.662,-5.000],[0.00000000,0.96497178,0.26235368,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.994,120.636,-5.000],[0.00000000,0.96003935,0.27986506,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.712,120.618,-5.000],[0.00000000,0.95465237,0.29772276,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.430,120.600,-5.000],[0.00000000,0.94878150,0.31593302,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.767,120.589,-5.000],[0.00000000,0.94236611,0.33458349,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.103,120.579,-5.000],[0.00000000,0.93536052,0.35369576,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.061,120.575,-5.000],[0.00000000,0.92767883,0.37337914,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.019,120.572,-5.000],[0.00000000,0.91924374,0.39368890,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.900,120.575,-5.000],[0.00000000,0.90911093,0.41655411,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.187,120.577,-2.946],[0.00000000,0.89958292,0.43675001,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.544,120.583,-1.473],[0.00000000,0.89109424,0.45381830,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,120.589,0.000],[0.00000000,0.88179785,0.47162756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,120.589,5.000],[0.00000000,0.88179785,0.47162756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,120.589,6.000],[0.00000000,0.88179785,0.47162756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,120.589,15.000],[0.00000000,0.88179785,0.47162756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_106()
    MoveL [[167.750,116.116,6.000],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.750,116.116,5.000],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.750,116.116,0.000],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[175.732,115.579,-5.000],[0.00000000,0.98829392,0.15256191,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.708,115.379,-5.000],[0.00000000,0.98809574,0.15384018,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.555,115.098,-5.000],[0.00000000,0.98507040,0.17215201,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.401,114.817,-5.000],[0.00000000,0.98166173,0.19063116,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.859,114.544,-5.000],[0.00000000,0.97840500,0.20669700,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.316,114.271,-5.000],[0.00000000,0.97482004,0.22299304,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.385,114.006,-5.000],[0.00000000,0.97090469,0.23946625,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.454,113.741,-5.000],[0.00000000,0.96661543,0.25623157,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.135,113.485,-5.000],[0.00000000,0.96195037,0.27322425,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.816,113.228,-5.000],[0.00000000,0.95684702,0.29059212,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.110,112.979,-5.000],[0.00000000,0.95130335,0.30825628,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.403,112.730,-5.000],[0.00000000,0.94522725,0.32641299,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.310,112.490,-5.000],[0.00000000,0.93861469,0.34496734,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.217,112.249,-5.000],[0.00000000,0.93132415,0.36419133,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.569,112.093,-5.000],[0.00000000,0.92613003,0.37720441,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.920,111.938,-5.000],[0.00000000,0.92055215,0.39061969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.261,111.783,-3.534],[0.00000000,0.91456780,0.40443262,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.081,111.576,-1.767],[0.00000000,0.90533423,0.42469981,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,111.370,0.000],[0.00000000,0.89493783,0.44619085,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,111.370,5.000],[0.00000000,0.89493783,0.44619085,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,111.370,6.000],[0.00000000,0.89493783,0.44619085,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,111.370,15.000],[0.00000000,0.89493783,0.44619085,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_107()
    MoveL [[167.383,110.657,6.000],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.383,110.657,5.000],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.383,110.657,0.000],[0.00000000,0.98881725,0.14913229,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[175.365,110.121,-5.000],[0.00000000,0.98941046,0.14514454,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.342,109.921,-5.000],[0.00000000,0.98962753,0.14365710,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.163,109.400,-5.000],[0.00000000,0.98766959,0.15655282,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.983,108.879,-5.000],[0.00000000,0.98550448,0.16964942,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.412,108.367,-5.000],[0.00000000,0.98273804,0.18500253,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.841,107.854,-5.000],[0.00000000,0.97967368,0.20059778,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.878,107.350,-5.000],[0.00000000,0.97633606,0.21625885,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.915,106.846,-5.000],[0.00000000,0.97266150,0.23222747,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.559,106.351,-5.000],[0.00000000,0.96868712,0.24828463,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.203,105.856,-5.000],[0.00000000,0.96432053,0.26473746,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.453,105.369,-5.000],[0.00000000,0.95961679,0.28131053,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.703,104.882,-5.000],[0.00000000,0.95443961,0.29840413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.559,104.404,-5.000],[0.00000000,0.94886980,0.31566772,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.415,103.926,-5.000],[0.00000000,0.94270031,0.33364071,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.200,103.549,-5.000],[0.00000000,0.93740489,0.34824141,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.985,103.171,-5.000],[0.00000000,0.93160264,0.36347836,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[243.336,102.988,-4.148],[0.00000000,0.92858182,0.37112776,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[246.398,102.529,-2.213],[0.00000000,0.91921939,0.39374575,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[247.929,102.299,-1.245],[0.00000000,0.91404640,0.40560964,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[249.460,102.069,-0.278],[0.00000000,0.90848707,0.41791296,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[249.900,102.006,0.000],[0.00000000,0.90776245,0.41948461,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,102.006,5.000],[0.00000000,0.90776245,0.41948461,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,102.006,6.000],[0.00000000,0.90776245,0.41948461,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,102.006,15.000],[0.00000000,0.90776245,0.41948461,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_108()
    MoveL [[170.197,104.985,6.000],[0.00000000,0.97659114,-0.21510404,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[170.197,104.985,5.000],[0.00000000,0.97659114,-0.21510404,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[170.197,104.985,0.000],[0.00000000,0.97659114,-0.21510404,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[174.086,104.724,-2.436],[0.00000000,0.97659114,-0.21510404,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.975,104.463,-4.872],[0.00000000,0.97305993,-0.23055230,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[178.178,104.436,-5.000],[0.00000000,0.97273562,-0.23191684,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[181.839,103.956,-5.000],[0.00000000,0.96653982,-0.25651661,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.566,102.942,-5.000],[0.00000000,0.96007632,-0.27973821,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.966,102.190,-5.000],[0.00000000,0.95458123,-0.29795078,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.366,101.438,-5.000],[0.00000000,0.94864801,-0.31633360,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.371,100.695,-5.000],[0.00000000,0.94213441,-0.33523537,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.375,99.952,-5.000],[0.00000000,0.93511205,-0.35435216,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.982,99.218,-5.000],[0.00000000,0.92737955,-0.37412187,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.589,98.483,-5.000],[0.00000000,0.91903976,-0.39416484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.796,97.759,-5.000],[0.00000000,0.90980165,-0.41504331,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.004,97.034,-5.000],[0.00000000,0.89981342,-0.43627492,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.809,96.319,-5.000],[0.00000000,0.88864186,-0.45860184,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.613,95.603,-5.000],[0.00000000,0.87650149,-0.48139915,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[237.230,95.268,-5.000],[0.00000000,0.87010102,-0.49287343,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[238.846,94.933,-5.000],[0.00000000,0.86342289,-0.50448083,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[240.462,94.598,-5.000],[0.00000000,0.85644687,-0.51623518,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[242.078,94.263,-5.000],[0.00000000,0.84914950,-0.52815256,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[242.410,94.194,-4.788],[0.00000000,0.84760569,-0.53062661,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[245.023,93.587,-3.111],[0.00000000,0.83402321,-0.55172936,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[246.329,93.283,-2.273],[0.00000000,0.82673990,-0.56258434,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[247.636,92.980,-1.435],[0.00000000,0.81908260,-0.57367560,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[248.381,92.807,-0.957],[0.00000000,0.82990328,-0.55790730,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[249.141,92.712,-0.478],[0.00000000,0.84421823,-0.53599961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[249.900,92.618,0.000],[0.00000000,0.84421823,-0.53599961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,92.618,5.000],[0.00000000,0.84421823,-0.53599961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,92.618,6.000],[0.00000000,0.84421823,-0.53599961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,92.618,15.000],[0.00000000,0.84421823,-0.53599961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_109()
    MoveL [[242.019,52.945,6.000],[0.00000000,0.75313333,-0.65786791,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[242.019,52.945,5.000],[0.00000000,0.75313333,-0.65786791,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[242.019,52.945,0.000],[0.00000000,0.75313333,-0.65786791,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[236.172,48.042,-4.770],[0.00000000,0.75313333,-0.65786791,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[235.889,47.805,-5.000],[0.00000000,0.75221334,-0.65891964,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[231.837,44.407,-5.000],[0.00000000,0.73885328,-0.67386633,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.522,42.782,-5.000],[0.00000000,0.72199699,-0.69189620,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.208,41.157,-5.000],[0.00000000,0.70509694,-0.70911093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.893,39.533,-5.000],[0.00000000,0.69248562,-0.72143168,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.578,37.908,-5.000],[0.00000000,0.67997459,-0.73323568,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.099,36.304,-5.000],[0.00000000,0.66773190,-0.74440185,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.620,34.699,-5.000],[0.00000000,0.65556502,-0.75513873,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.140,33.095,-5.000],[0.00000000,0.64346247,-0.76547766,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.661,31.491,-5.000],[0.00000000,0.63141457,-0.77544545,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.016,29.904,-5.000],[0.00000000,0.61977647,-0.78477839,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.371,28.316,-5.000],[0.00000000,0.60818632,-0.79379431,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.726,26.729,-5.000],[0.00000000,0.59663765,-0.80251076,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.081,25.142,-5.000],[0.00000000,0.58512488,-0.81094320,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.269,23.568,-5.000],[0.00000000,0.57397257,-0.81887453,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.456,21.994,-5.000],[0.00000000,0.56285323,-0.82655686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.644,20.420,-5.000],[0.00000000,0.55176279,-0.83400110,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.831,18.846,-5.000],[0.00000000,0.54069760,-0.84121704,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.868,15.720,-5.000],[0.00000000,0.51922904,-0.85463513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.904,12.594,-5.000],[0.00000000,0.49784465,-0.86726623,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.600,9.485,-5.000],[0.00000000,0.47706202,-0.87886963,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.295,6.376,-5.000],[0.00000000,0.45634122,-0.88980486,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.861,3.381,-5.000],[0.00000000,0.43898558,-0.89849411,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.194,0.277,-0.404],[0.00000000,0.42109039,-0.90701868,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[153.145,0.254,-0.370],[0.00000000,0.40762981,-0.91314727,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[153.096,0.231,-0.336],[0.00000000,0.39408008,-0.91907611,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[153.047,0.209,-0.303],[0.00000000,0.38044415,-0.92480390,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[152.999,0.186,-0.269],[0.00000000,0.36672502,-0.93032938,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[152.946,0.175,-0.235],[0.00000000,0.35292253,-0.93565255,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[152.893,0.164,-0.202],[0.00000000,0.33904283,-0.94077094,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[152.840,0.154,-0.168],[0.00000000,0.32508894,-0.94568345,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[152.788,0.143,-0.135],[0.00000000,0.31106392,-0.95038899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[152.577,0.100,0.000],[0.00000000,0.31058360,-0.95054607,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[152.577,0.100,5.000],[0.00000000,0.31058360,-0.95054607,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[152.577,0.100,6.000],[0.00000000,0.31058360,-0.95054607,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[152.577,0.100,15.000],[0.00000000,0.31058360,-0.95054607,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_110()
    MoveL [[240.191,63.581,6.000],[0.00000000,0.15438801,0.98801029,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[240.191,63.581,5.000],[0.00000000,0.15438801,0.98801029,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[240.191,63.581,0.000],[0.00000000,0.15438801,0.98801029,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[234.061,58.441,-5.000],[0.00000000,0.15902803,0.98727407,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.846,51.552,-5.000],[0.00000000,0.16524067,0.98625327,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.518,48.236,-5.000],[0.00000000,0.14850483,0.98891168,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.190,44.920,-5.000],[0.00000000,0.13367306,0.99102548,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.507,41.616,-5.000],[0.00000000,0.11927232,0.99286158,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.825,38.312,-5.000],[0.00000000,0.10608230,0.99435735,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.748,31.723,-5.000],[0.00000000,0.08069598,0.99673876,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.958,25.149,-5.000],[0.00000000,0.05658707,0.99839767,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.452,18.586,-5.000],[0.00000000,0.03322599,0.99944786,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.228,12.032,-5.000],[0.00000000,0.01028895,0.99994707,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.284,5.483,-5.000],[0.00000000,0.01065079,-0.99994328,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.074,3.504,-5.000],[0.00000000,0.01828469,-0.99983282,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.834,0.100,0.000],[0.00000000,0.03119789,-0.99951323,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.834,0.100,5.000],[0.00000000,0.03119789,-0.99951323,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.834,0.100,6.000],[0.00000000,0.03119789,-0.99951323,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.834,0.100,15.000],[0.00000000,0.03119789,-0.99951323,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_111()
    MoveL [[234.199,70.726,6.000],[0.00000000,0.15438801,0.98801029,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[234.199,70.726,5.000],[0.00000000,0.15438801,0.98801029,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[234.199,70.726,0.000],[0.00000000,0.15438801,0.98801029,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.069,65.586,-5.000],[0.00000000,0.15428326,0.98802666,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.854,58.698,-5.000],[0.00000000,0.15414289,0.98804857,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.828,55.315,-5.000],[0.00000000,0.13209704,0.99123679,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.802,51.932,-5.000],[0.00000000,0.11193762,0.99371524,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.395,48.532,-5.000],[0.00000000,0.09805833,0.99518067,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.988,45.132,-5.000],[0.00000000,0.08539827,0.99634689,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.415,38.304,-5.000],[0.00000000,0.06100356,0.99813755,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.085,31.451,-5.000],[0.00000000,0.03782423,0.99928441,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.999,24.578,-5.000],[0.00000000,0.01533226,0.99988245,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.160,17.687,-5.000],[0.00000000,0.00679284,-0.99997693,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.570,10.781,-5.000],[0.00000000,0.02875576,-0.99958647,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.230,3.861,-5.000],[0.00000000,0.04682143,-0.99890328,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[133.511,3.520,-5.000],[0.00000000,0.04599110,-0.99894185,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[126.279,0.100,0.000],[0.00000000,0.03763912,-0.99929140,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[126.279,0.100,5.000],[0.00000000,0.03763912,-0.99929140,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.279,0.100,6.000],[0.00000000,0.03763912,-0.99929140,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.279,0.100,15.000],[0.00000000,0.03763912,-0.99929140,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_112()
    MoveL [[224.045,74.381,6.000],[0.00000000,0.15438801,0.98801029,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[224.045,74.381,5.000],[0.00000000,0.15438801,0.98801029,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[224.045,74.381,0.000],[0.00000000,0.15438801,0.98801029,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[217.915,69.240,-5.000],[0.00000000,0.14705318,0.98912859,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.863,65.843,-5.000],[0.00000000,0.14220050,0.98983787,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.001,64.118,-5.000],[0.00000000,0.12809204,0.99176229,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.138,62.393,-5.000],[0.00000000,0.11451237,0.99342182,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.414,58.944,-5.000],[0.00000000,0.08869150,0.99605914,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.152,51.953,-5.000],[0.00000000,0.06357378,0.99797714,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.082,44.885,-5.000],[0.00000000,0.04044905,0.99918160,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.211,37.754,-5.000],[0.00000000,0.01840964,0.99983053,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.546,30.571,-5.000],[0.00000000,0.00305346,-0.99999534,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.093,23.343,-5.000],[0.00000000,0.02424461,-0.99970606,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.856,16.078,-5.000],[0.00000000,0.04535505,-0.99897093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.241,10.688,-5.000],[0.00000000,0.06364493,-0.99797261,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.019,8.882,-5.000],[0.00000000,0.05779434,-0.99832851,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[131.841,8.782,-4.872],[0.00000000,0.05746876,-0.99834731,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[128.335,7.079,-2.436],[0.00000000,0.04274887,-0.99908585,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.828,5.377,0.000],[0.00000000,0.04274887,-0.99908585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.828,5.377,5.000],[0.00000000,0.04274887,-0.99908585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[124.828,5.377,6.000],[0.00000000,0.04274887,-0.99908585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[124.828,5.377,15.000],[0.00000000,0.04274887,-0.99908585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_113()
    MoveL [[128.468,0.100,6.000],[0.00000000,0.03824854,0.99926826,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.468,0.100,5.000],[0.00000000,0.03824854,0.99926826,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.468,0.100,0.000],[0.00000000,0.03824854,0.99926826,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.242,6.519,-5.000],[0.00000000,0.03224896,0.99947987,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.553,8.282,-5.000],[0.00000000,0.03060106,0.99953168,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.808,10.082,-5.000],[0.00000000,0.01129512,0.99993621,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.063,12.073,-5.000],[0.00000000,0.01117328,-0.99993758,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.310,14.256,-5.000],[0.00000000,0.03199395,-0.99948806,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.544,16.633,-5.000],[0.00000000,0.05126874,-0.99868489,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.760,19.204,-5.000],[0.00000000,0.06910564,-0.99760935,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.953,21.968,-5.000],[0.00000000,0.08561367,-0.99632841,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.119,24.925,-5.000],[0.00000000,0.10089932,-0.99489664,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.254,28.073,-5.000],[0.00000000,0.11830570,-0.99297722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.420,34.938,-5.000],[0.00000000,0.14012261,-0.99013416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.430,42.552,-5.000],[0.00000000,0.16208167,-0.98677735,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.268,50.905,-5.000],[0.00000000,0.18117844,-0.98345024,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.926,59.985,-5.000],[0.00000000,0.19409376,-0.98098298,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.790,65.202,-5.000],[0.00000000,0.19569447,-0.98066491,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.097,73.094,0.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.097,73.094,5.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.097,73.094,6.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.097,73.094,15.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_114()
    MoveL [[140.039,0.100,6.000],[0.00000000,0.04418931,0.99902318,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.039,0.100,5.000],[0.00000000,0.04418931,0.99902318,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.039,0.100,0.000],[0.00000000,0.04418931,0.99902318,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.068,2.761,-2.091],[0.00000000,0.03359747,0.99943545,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.581,4.931,-3.745],[0.00000000,0.01134048,0.99993569,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.652,6.630,-5.000],[0.00000000,0.00494621,-0.99998777,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[145.059,7.276,-5.000],[0.00000000,0.01113656,-0.99993799,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[146.499,9.796,-5.000],[0.00000000,0.03196442,-0.99948901,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.899,12.492,-5.000],[0.00000000,0.05124508,-0.99868611,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.258,15.364,-5.000],[0.00000000,0.06908672,-0.99761066,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.573,18.412,-5.000],[0.00000000,0.08559853,-0.99632971,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.845,21.635,-5.000],[0.00000000,0.10088720,-0.99489787,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.070,25.033,-5.000],[0.00000000,0.11828468,-0.99297972,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.379,32.352,-5.000],[0.00000000,0.14009677,-0.99013782,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.494,40.365,-5.000],[0.00000000,0.16206462,-0.98678015,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.411,49.070,-5.000],[0.00000000,0.18116700,-0.98345235,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.125,58.462,-5.000],[0.00000000,0.19408914,-0.98098390,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.877,69.039,-5.000],[0.00000000,0.19639515,-0.98052483,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.184,76.931,0.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[164.184,76.931,5.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.184,76.931,6.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.184,76.931,15.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_115()
    MoveL [[151.493,0.100,6.000],[0.00000000,0.00907477,0.99995882,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.493,0.100,5.000],[0.00000000,0.00907477,0.99995882,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.493,0.100,0.000],[0.00000000,0.00907477,0.99995882,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[152.274,1.290,-0.889],[0.00000000,0.00907477,0.99995882,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[153.056,2.479,-1.779],[0.00000000,0.00642556,-0.99997936,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[153.762,3.715,-2.668],[0.00000000,0.02192434,-0.99975963,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[154.688,5.336,-3.836],[0.00000000,0.03194154,-0.99948974,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.547,6.990,-5.000],[0.00000000,0.04251573,-0.99909580,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[156.254,8.352,-5.000],[0.00000000,0.05122620,-0.99868708,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[157.756,11.525,-5.000],[0.00000000,0.06907122,-0.99761173,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.194,14.856,-5.000],[0.00000000,0.08558585,-0.99633080,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.570,18.345,-5.000],[0.00000000,0.10087684,-0.99489892,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.885,21.993,-5.000],[0.00000000,0.11826623,-0.99298192,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.338,29.766,-5.000],[0.00000000,0.14007373,-0.99014108,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.559,38.179,-5.000],[0.00000000,0.16204907,-0.98678270,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.554,47.235,-5.000],[0.00000000,0.18115638,-0.98345430,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.325,56.938,-5.000],[0.00000000,0.19408482,-0.98098475,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.076,67.515,-5.000],[0.00000000,0.19639330,-0.98052520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.383,75.408,0.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.383,75.408,5.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.383,75.408,6.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.383,75.408,15.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_116()
    MoveL [[162.377,0.100,6.000],[0.00000000,0.00494527,0.99998777,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.377,0.100,5.000],[0.00000000,0.00494527,0.99998777,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.377,0.100,0.000],[0.00000000,0.00494527,0.99998777,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[162.627,0.488,-0.289],[0.00000000,0.00494527,0.99998777,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[162.878,0.877,-0.578],[0.00000000,0.01850184,-0.99982883,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[163.091,1.287,-0.867],[0.00000000,0.04193877,-0.99912018,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[164.610,4.211,-2.926],[0.00000000,0.05121078,-0.99868787,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.029,7.211,-5.000],[0.00000000,0.06662138,-0.99777833,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[166.253,7.685,-5.000],[0.00000000,0.06905829,-0.99761263,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[167.814,11.299,-5.000],[0.00000000,0.08557508,-0.99633173,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.295,15.055,-5.000],[0.00000000,0.10086788,-0.99489983,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.700,18.952,-5.000],[0.00000000,0.11824990,-0.99298387,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.297,27.179,-5.000],[0.00000000,0.14005305,-0.99014400,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.624,35.992,-5.000],[0.00000000,0.16203483,-0.98678504,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.696,45.400,-5.000],[0.00000000,0.18114651,-0.98345612,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.524,55.415,-5.000],[0.00000000,0.19408076,-0.98098555,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.388,60.632,-5.000],[0.00000000,0.19568665,-0.98066647,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.695,68.524,0.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.695,68.524,5.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.695,68.524,6.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.695,68.524,15.000],[0.00000000,0.19811519,-0.98017875,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_117()
    MoveL [[100.265,89.583,6.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.265,89.583,5.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.265,89.583,0.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[99.384,97.535,-5.000],[0.00000000,0.33105265,-0.94361228,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.802,102.790,-5.000],[0.00000000,0.33152681,-0.94344580,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.340,115.404,-5.000],[0.00000000,0.33528615,-0.94211634,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.818,127.393,-5.000],[0.00000000,0.34069949,-0.94017225,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.235,138.760,-5.000],[0.00000000,0.34671827,-0.93796932,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.589,149.509,-5.000],[0.00000000,0.35344744,-0.93545439,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.879,159.644,-5.000],[0.00000000,0.36101695,-0.93255925,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.103,169.168,-5.000],[0.00000000,0.36958933,-0.92919520,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.258,178.089,-5.000],[0.00000000,0.37937002,-0.92524504,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.339,186.413,-5.000],[0.00000000,0.38748365,-0.92187658,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.087,191.550,-5.000],[0.00000000,0.38863641,-0.92139120,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.192,199.323,0.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[82.192,199.323,5.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.192,199.323,6.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.192,199.323,15.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_118()
    MoveL [[91.596,83.156,6.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.596,83.156,5.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.596,83.156,0.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[90.715,91.108,-5.000],[0.00000000,0.33084434,-0.94368534,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.534,101.763,-5.000],[0.00000000,0.33152658,-0.94344588,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.083,114.281,-5.000],[0.00000000,0.33528560,-0.94211653,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.575,126.164,-5.000],[0.00000000,0.34069875,-0.94017252,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.008,137.413,-5.000],[0.00000000,0.34671724,-0.93796970,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.382,148.030,-5.000],[0.00000000,0.35344599,-0.93545493,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.697,158.016,-5.000],[0.00000000,0.36101488,-0.93256006,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.953,167.372,-5.000],[0.00000000,0.36958630,-0.92919641,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.147,176.101,-5.000],[0.00000000,0.37936549,-0.92524690,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.280,184.204,-5.000],[0.00000000,0.38748093,-0.92187772,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.741,194.620,-5.000],[0.00000000,0.38914119,-0.92117812,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.846,202.393,0.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[71.846,202.393,5.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.846,202.393,6.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.846,202.393,15.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_119()
    MoveL [[82.327,82.129,6.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.327,82.129,5.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.327,82.129,0.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[81.446,90.081,-5.000],[0.00000000,0.33084424,-0.94368538,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.266,100.737,-5.000],[0.00000000,0.33152634,-0.94344596,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.826,113.158,-5.000],[0.00000000,0.33528505,-0.94211673,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.331,124.935,-5.000],[0.00000000,0.34069799,-0.94017279,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.781,136.066,-5.000],[0.00000000,0.34671618,-0.93797009,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.175,146.551,-5.000],[0.00000000,0.35344450,-0.93545550,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.516,156.388,-5.000],[0.00000000,0.36101273,-0.93256089,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.803,165.576,-5.000],[0.00000000,0.36958314,-0.92919767,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.037,174.113,-5.000],[0.00000000,0.37936072,-0.92524885,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.220,181.996,-5.000],[0.00000000,0.38747805,-0.92187893,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.681,192.412,-5.000],[0.00000000,0.38913996,-0.92117864,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.786,200.184,0.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[62.786,200.184,5.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.786,200.184,6.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.786,200.184,15.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_120()
    MoveL [[72.461,86.503,6.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[72.461,86.503,5.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[72.461,86.503,0.000],[0.00000000,0.33033513,-0.94386371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[71.580,94.454,-5.000],[0.00000000,0.33105222,-0.94361243,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.998,99.710,-5.000],[0.00000000,0.33152611,-0.94344605,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.569,112.035,-5.000],[0.00000000,0.33528448,-0.94211693,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.087,123.706,-5.000],[0.00000000,0.34069722,-0.94017307,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.554,134.719,-5.000],[0.00000000,0.34671511,-0.93797049,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.968,145.072,-5.000],[0.00000000,0.35344297,-0.93545607,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.334,154.761,-5.000],[0.00000000,0.36101051,-0.93256175,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.652,163.780,-5.000],[0.00000000,0.36957984,-0.92919898,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.927,172.125,-5.000],[0.00000000,0.37935570,-0.92525091,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.161,179.787,-5.000],[0.00000000,0.38747502,-0.92188021,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.908,184.925,-5.000],[0.00000000,0.38863122,-0.92139339,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.014,192.697,0.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[55.014,192.697,5.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.014,192.697,6.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.014,192.697,15.000],[0.00000000,0.39037926,-0.92065413,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_121()
    MoveL [[26.629,167.722,6.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.629,167.722,5.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.629,167.722,0.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.918,159.908,-5.000],[0.00000000,0.17129363,-0.98522002,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.787,154.742,-5.000],[0.00000000,0.17028233,-0.98539532,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.010,142.662,-5.000],[0.00000000,0.16297949,-0.98662946,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.858,130.067,-5.000],[0.00000000,0.15383774,-0.98809612,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.331,116.962,-5.000],[0.00000000,0.14542208,-0.98936971,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.427,103.347,-5.000],[0.00000000,0.13765424,-0.99048034,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.146,89.227,-5.000],[0.00000000,0.13046605,-0.99145278,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.495,77.758,-5.000],[0.00000000,0.12917472,-0.99162185,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[1.489,74.601,-2.929],[0.00000000,0.12881920,-0.99166810,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,70.125,0.000],[0.00000000,0.13062974,-0.99143122,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,70.125,5.000],[0.00000000,0.13062974,-0.99143122,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,70.125,6.000],[0.00000000,0.13062974,-0.99143122,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,70.125,15.000],[0.00000000,0.13062974,-0.99143122,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_122()
    MoveL [[36.900,171.035,6.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.900,171.035,5.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.900,171.035,0.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[35.189,163.220,-5.000],[0.00000000,0.17173796,-0.98514267,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.896,152.747,-5.000],[0.00000000,0.17028317,-0.98539517,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.077,140.483,-5.000],[0.00000000,0.16298099,-0.98662921,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.883,127.722,-5.000],[0.00000000,0.15383890,-0.98809594,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.315,114.463,-5.000],[0.00000000,0.14542300,-0.98936957,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.371,100.708,-5.000],[0.00000000,0.13765496,-0.99048024,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.051,86.458,-5.000],[0.00000000,0.13046663,-0.99145270,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.356,71.713,-5.000],[0.00000000,0.12379849,-0.99230738,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.285,56.474,-5.000],[0.00000000,0.12049890,-0.99271346,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.628,48.499,-5.000],[0.00000000,0.12045379,-0.99271894,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,40.909,0.000],[0.00000000,0.12041086,-0.99272414,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,40.909,5.000],[0.00000000,0.12041086,-0.99272414,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,40.909,6.000],[0.00000000,0.12041086,-0.99272414,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,40.909,15.000],[0.00000000,0.12041086,-0.99272414,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_123()
    MoveL [[46.009,169.040,6.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.009,169.040,5.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.009,169.040,0.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[44.298,161.225,-5.000],[0.00000000,0.17173831,-0.98514261,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.004,150.753,-5.000],[0.00000000,0.17028399,-0.98539503,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.144,138.305,-5.000],[0.00000000,0.16298244,-0.98662897,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.908,125.376,-5.000],[0.00000000,0.15384003,-0.98809577,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.299,111.965,-5.000],[0.00000000,0.14542389,-0.98936944,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.314,98.069,-5.000],[0.00000000,0.13765567,-0.99048014,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.955,83.690,-5.000],[0.00000000,0.13046719,-0.99145263,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.222,68.826,-5.000],[0.00000000,0.12379894,-0.99230732,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.115,53.476,-5.000],[0.00000000,0.11906655,-0.99288628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.668,43.324,-5.000],[0.00000000,0.11819551,-0.99299034,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.096,35.749,0.000],[0.00000000,0.11754547,-0.99306750,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.096,35.749,5.000],[0.00000000,0.11754547,-0.99306750,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.096,35.749,6.000],[0.00000000,0.11754547,-0.99306750,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.096,35.749,15.000],[0.00000000,0.11754547,-0.99306750,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_124()
    MoveL [[53.956,161.738,6.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.956,161.738,5.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.956,161.738,0.000],[0.00000000,0.17282328,-0.98495285,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[52.245,153.923,-5.000],[0.00000000,0.17129511,-0.98521977,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.113,148.758,-5.000],[0.00000000,0.17028478,-0.98539489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.211,136.127,-5.000],[0.00000000,0.16298385,-0.98662874,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.934,123.031,-5.000],[0.00000000,0.15384114,-0.98809559,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.282,109.466,-5.000],[0.00000000,0.14542476,-0.98936931,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.258,95.430,-5.000],[0.00000000,0.13765636,-0.99048005,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.860,80.921,-5.000],[0.00000000,0.13046775,-0.99145255,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.089,65.938,-5.000],[0.00000000,0.12379939,-0.99230727,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.945,50.478,-5.000],[0.00000000,0.11906675,-0.99288625,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.244,45.471,-5.000],[0.00000000,0.11846140,-0.99295866,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.672,37.895,0.000],[0.00000000,0.11754547,-0.99306750,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[18.672,37.895,5.000],[0.00000000,0.11754547,-0.99306750,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.672,37.895,6.000],[0.00000000,0.11754547,-0.99306750,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.672,37.895,15.000],[0.00000000,0.11754547,-0.99306750,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_125()
    MoveL [[87.562,151.638,6.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.562,151.638,5.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.562,151.638,0.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[94.743,155.164,-5.000],[0.00000000,0.96140558,-0.27513506,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.490,157.494,-5.000],[0.00000000,0.96085349,-0.27705698,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.121,164.783,-5.000],[0.00000000,0.95652517,-0.29164978,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.879,171.362,-5.000],[0.00000000,0.95032658,-0.31125454,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.766,177.235,-5.000],[0.00000000,0.94362515,-0.33101596,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.785,182.403,-5.000],[0.00000000,0.93642926,-0.35085643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.938,186.867,-5.000],[0.00000000,0.93072074,-0.36573063,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.064,188.166,-5.000],[0.00000000,0.92994312,-0.36770341,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.818,190.133,0.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.818,190.133,5.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.818,190.133,6.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.818,190.133,15.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_126()
    MoveL [[78.575,157.614,6.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.575,157.614,5.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.575,157.614,0.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[85.756,161.140,-5.000],[0.00000000,0.96164671,-0.27429110,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.380,165.865,-5.000],[0.00000000,0.96085334,-0.27705750,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.352,173.312,-5.000],[0.00000000,0.95652487,-0.29165077,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.464,180.040,-5.000],[0.00000000,0.95032631,-0.31125537,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.717,186.047,-5.000],[0.00000000,0.94362492,-0.33101662,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.110,191.336,-5.000],[0.00000000,0.93642909,-0.35085689,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.646,195.906,-5.000],[0.00000000,0.93072067,-0.36573081,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.038,198.541,-5.000],[0.00000000,0.92960034,-0.36856913,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.793,200.507,0.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.793,200.507,5.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.793,200.507,6.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.793,200.507,15.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_127()
    MoveL [[74.465,165.984,6.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[74.465,165.984,5.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[74.465,165.984,0.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[81.647,169.510,-5.000],[0.00000000,0.96164665,-0.27429131,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.270,174.235,-5.000],[0.00000000,0.96085319,-0.27705801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.584,181.842,-5.000],[0.00000000,0.95652459,-0.29165171,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.050,188.717,-5.000],[0.00000000,0.95032605,-0.31125617,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.668,194.859,-5.000],[0.00000000,0.94362470,-0.33101725,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.436,200.269,-5.000],[0.00000000,0.93642892,-0.35085734,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.354,204.944,-5.000],[0.00000000,0.93072061,-0.36573099,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.746,207.579,-5.000],[0.00000000,0.92960031,-0.36856920,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.501,209.546,0.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.501,209.546,5.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.501,209.546,6.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.501,209.546,15.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_128()
    MoveL [[75.233,176.749,6.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[75.233,176.749,5.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[75.233,176.749,0.000],[0.00000000,0.96223353,-0.27222532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[82.414,180.275,-5.000],[0.00000000,0.96140532,-0.27513597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.160,182.606,-5.000],[0.00000000,0.96085306,-0.27705849,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.816,190.371,-5.000],[0.00000000,0.95652431,-0.29165261,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.636,197.394,-5.000],[0.00000000,0.95032580,-0.31125693,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.618,203.672,-5.000],[0.00000000,0.94362449,-0.33101785,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.762,209.202,-5.000],[0.00000000,0.93642877,-0.35085776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.062,213.983,-5.000],[0.00000000,0.93072054,-0.36573115,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.188,215.283,-5.000],[0.00000000,0.92994300,-0.36770372,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.942,217.249,0.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[184.942,217.249,5.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.942,217.249,6.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.942,217.249,15.000],[0.00000000,0.92875871,-0.37068485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_129()
    MoveL [[149.644,249.900,6.000],[0.00000000,0.42244918,-0.90638661,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.644,249.900,5.000],[0.00000000,0.42244918,-0.90638661,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.644,249.900,0.000],[0.00000000,0.42244918,-0.90638661,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[152.035,242.418,-4.909],[0.00000000,0.42216324,-0.90651983,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[152.079,242.280,-5.000],[0.00000000,0.42217550,-0.90651412,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[154.712,234.006,-5.000],[0.00000000,0.42290739,-0.90617291,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.647,224.924,-5.000],[0.00000000,0.42481948,-0.90527808,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.842,215.171,-5.000],[0.00000000,0.42646606,-0.90450357,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.296,204.743,-5.000],[0.00000000,0.42789884,-0.90382663,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.010,193.641,-5.000],[0.00000000,0.42915695,-0.90322993,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.984,181.864,-5.000],[0.00000000,0.43027049,-0.90270001,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.219,169.410,-5.000],[0.00000000,0.43126303,-0.90222624,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.714,156.280,-5.000],[0.00000000,0.43215329,-0.90180016,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.470,142.472,-5.000],[0.00000000,0.43295629,-0.90141492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.487,127.987,-5.000],[0.00000000,0.43351499,-0.90114635,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.221,122.992,-5.000],[0.00000000,0.43358557,-0.90111240,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.845,115.434,0.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.845,115.434,5.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.845,115.434,6.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.845,115.434,15.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_130()
    MoveL [[159.422,249.900,6.000],[0.00000000,0.42348738,-0.90590200,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[159.422,249.900,5.000],[0.00000000,0.42348738,-0.90590200,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[159.422,249.900,0.000],[0.00000000,0.42348738,-0.90590200,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[160.928,245.223,-3.071],[0.00000000,0.42268261,-0.90627778,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.864,242.282,-5.000],[0.00000000,0.42276167,-0.90624090,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.591,236.855,-5.000],[0.00000000,0.42290759,-0.90617282,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.514,227.810,-5.000],[0.00000000,0.42481961,-0.90527802,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.698,218.088,-5.000],[0.00000000,0.42646614,-0.90450353,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.143,207.689,-5.000],[0.00000000,0.42789890,-0.90382661,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.849,196.612,-5.000],[0.00000000,0.42915699,-0.90322992,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.816,184.856,-5.000],[0.00000000,0.43027052,-0.90270000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.044,172.422,-5.000],[0.00000000,0.43126305,-0.90222624,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.533,159.309,-5.000],[0.00000000,0.43215330,-0.90180016,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.284,145.517,-5.000],[0.00000000,0.43295630,-0.90141491,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.296,131.046,-5.000],[0.00000000,0.43351500,-0.90114635,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.812,120.918,-5.000],[0.00000000,0.43361656,-0.90109749,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.436,113.360,0.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[205.436,113.360,5.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.436,113.360,6.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.436,113.360,15.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_131()
    MoveL [[169.199,249.900,6.000],[0.00000000,0.42761422,-0.90396133,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.199,249.900,5.000],[0.00000000,0.42761422,-0.90396133,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.199,249.900,0.000],[0.00000000,0.42761422,-0.90396133,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[169.822,248.027,-1.233],[0.00000000,0.42474811,-0.90531157,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.649,242.284,-5.000],[0.00000000,0.42347865,-0.90590608,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.470,239.703,-5.000],[0.00000000,0.42290778,-0.90617272,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.381,230.696,-5.000],[0.00000000,0.42481973,-0.90527797,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.555,221.006,-5.000],[0.00000000,0.42646622,-0.90450349,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.990,210.635,-5.000],[0.00000000,0.42789895,-0.90382658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.688,199.582,-5.000],[0.00000000,0.42915702,-0.90322990,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.648,187.848,-5.000],[0.00000000,0.43027054,-0.90269998,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.869,175.433,-5.000],[0.00000000,0.43126307,-0.90222623,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.352,162.337,-5.000],[0.00000000,0.43215331,-0.90180015,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.098,148.561,-5.000],[0.00000000,0.43295631,-0.90141491,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.104,134.104,-5.000],[0.00000000,0.43351500,-0.90114635,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.621,123.977,-5.000],[0.00000000,0.43361656,-0.90109749,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.245,116.419,0.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.245,116.419,5.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.245,116.419,6.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.245,116.419,15.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_132()
    MoveL [[178.979,249.900,6.000],[0.00000000,0.42365731,-0.90582255,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[178.979,249.900,5.000],[0.00000000,0.42365731,-0.90582255,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[178.979,249.900,0.000],[0.00000000,0.42365731,-0.90582255,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.349,242.551,-4.826],[0.00000000,0.42379737,-0.90575702,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[181.435,242.286,-5.000],[0.00000000,0.42382760,-0.90574288,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[184.248,233.581,-5.000],[0.00000000,0.42481986,-0.90527791,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.411,223.924,-5.000],[0.00000000,0.42646630,-0.90450345,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.838,213.580,-5.000],[0.00000000,0.42789901,-0.90382655,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.527,202.552,-5.000],[0.00000000,0.42915706,-0.90322988,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.479,190.840,-5.000],[0.00000000,0.43027057,-0.90269997,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.694,178.444,-5.000],[0.00000000,0.43126309,-0.90222622,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.172,165.366,-5.000],[0.00000000,0.43215333,-0.90180014,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.911,151.605,-5.000],[0.00000000,0.43295632,-0.90141490,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.913,137.163,-5.000],[0.00000000,0.43351500,-0.90114635,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.648,132.168,-5.000],[0.00000000,0.43358558,-0.90111240,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.272,124.610,0.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.272,124.610,5.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.272,124.610,6.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.272,124.610,15.000],[0.00000000,0.43369234,-0.90106102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_133()
    MoveL [[227.778,126.710,6.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.778,126.710,5.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.778,126.710,0.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[220.340,123.766,-5.000],[0.00000000,0.95146469,-0.30775794,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.423,121.820,-5.000],[0.00000000,0.95199447,-0.30611522,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.919,117.449,-5.000],[0.00000000,0.95610021,-0.29303992,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.168,112.957,-5.000],[0.00000000,0.96170025,-0.27410331,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.174,108.351,-5.000],[0.00000000,0.96747304,-0.25297415,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.937,103.642,-5.000],[0.00000000,0.97257491,-0.23258987,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.103,101.253,-5.000],[0.00000000,0.97622440,-0.21676237,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.459,98.842,-5.000],[0.00000000,0.97913793,-0.20319671,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.004,96.413,-5.000],[0.00000000,0.98200578,-0.18885086,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.738,93.966,-5.000],[0.00000000,0.98480111,-0.17368586,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.659,91.505,-5.000],[0.00000000,0.98749264,-0.15766510,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.767,89.030,-5.000],[0.00000000,0.99004436,-0.14075566,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.060,86.544,-5.000],[0.00000000,0.99241534,-0.12293002,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.537,84.049,-5.000],[0.00000000,0.99455971,-0.10416804,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.194,81.546,-5.000],[0.00000000,0.99642694,-0.08445916,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.030,79.037,-5.000],[0.00000000,0.99760757,-0.06913123,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.661,74.962,-5.000],[0.00000000,0.99774971,-0.06704860,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.563,68.796,0.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[139.563,68.796,5.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.563,68.796,6.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.563,68.796,15.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_134()
    MoveL [[229.398,137.380,6.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.398,137.380,5.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.398,137.380,0.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.959,134.436,-5.000],[0.00000000,0.95123162,-0.30847756,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.991,130.490,-5.000],[0.00000000,0.95199548,-0.30611207,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.180,125.992,-5.000],[0.00000000,0.95610247,-0.29303254,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.096,121.345,-5.000],[0.00000000,0.96170307,-0.27409342,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.738,116.553,-5.000],[0.00000000,0.96747651,-0.25296086,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.108,111.619,-5.000],[0.00000000,0.97257730,-0.23257987,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.066,109.100,-5.000],[0.00000000,0.97622553,-0.21675726,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.206,106.547,-5.000],[0.00000000,0.97913916,-0.20319082,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.528,103.961,-5.000],[0.00000000,0.98200708,-0.18884409,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.032,101.342,-5.000],[0.00000000,0.98480247,-0.17367812,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.716,98.691,-5.000],[0.00000000,0.98749405,-0.15765629,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.582,96.008,-5.000],[0.00000000,0.99004578,-0.14074572,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.628,93.296,-5.000],[0.00000000,0.99241672,-0.12291890,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.855,90.553,-5.000],[0.00000000,0.99456100,-0.10415574,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.260,87.780,-5.000],[0.00000000,0.99642808,-0.08444574,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.843,84.979,-5.000],[0.00000000,0.99760806,-0.06912425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.012,76.716,-5.000],[0.00000000,0.99781094,-0.06613112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.914,70.551,0.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[128.914,70.551,5.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.914,70.551,6.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.914,70.551,15.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
ENDMODULE
