MODULE Bristle_P002
  ! bristle painting program Bristle: module 3 of 6: part 2, strokes 135..285; loaded and run by Bristle:main
  ! Strokes: examples/portrait_250.csv
  ! Stroke file sha256: 415164db453818e6fc917f6274a0d377d1f6570b28c970d0e521e266a6aebb26
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  PROC Part002()
    ! stroke 135: source stroke 26, grey50
    IF nLastStroke < 135 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[15.9210,30.3463,24.3496,0.0000,35.3042,142.0686],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_135;
      nLastStroke := 135;
    ENDIF
    ! stroke 136: source stroke 26, grey50
    IF nLastStroke < 136 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[14.9120,28.9448,26.5641,0.0000,34.4911,141.0596],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_136;
      nLastStroke := 136;
    ENDIF
    ! stroke 137: source stroke 22, grey50
    IF nLastStroke < 137 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.3479,29.9798,24.9310,0.0000,35.0892,100.4848],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_137;
      nLastStroke := 137;
    ENDIF
    ! stroke 138: source stroke 22, grey50
    IF nLastStroke < 138 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-1.3125,29.6270,25.4892,0.0000,34.8838,98.8244],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_138;
      nLastStroke := 138;
    ENDIF
    ! stroke 139: source stroke 22, grey50
    IF nLastStroke < 139 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-2.4389,28.6510,27.0253,0.0000,34.3238,97.6980],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_139;
      nLastStroke := 139;
    ENDIF
    ! stroke 140: source stroke 22, grey50
    IF nLastStroke < 140 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-3.0423,27.0230,29.5597,0.0000,33.4173,97.0945],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_140;
      nLastStroke := 140;
    ENDIF
    ! stroke 141: source stroke 23, grey50
    IF nLastStroke < 141 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[19.8097,13.7118,48.7172,0.0000,27.5710,94.8003],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_141;
      nLastStroke := 141;
    ENDIF
    ! stroke 142: source stroke 23, grey50
    IF nLastStroke < 142 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[17.8100,13.1761,49.4199,0.0000,27.4041,93.6610],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_142;
      nLastStroke := 142;
    ENDIF
    ! stroke 143: source stroke 23, grey50
    IF nLastStroke < 143 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[15.7698,12.6948,50.0460,0.0000,27.2592,89.5950],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_143;
      nLastStroke := 143;
    ENDIF
    ! stroke 144: source stroke 23, grey50
    IF nLastStroke < 144 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[13.6933,12.2701,50.5944,0.0000,27.1355,87.6508],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_144;
      nLastStroke := 144;
    ENDIF
    ! stroke 145: source stroke 29, grey70
    IF nLastStroke < 145 THEN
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
      MoveAbsJ [[17.0159,22.8833,35.8353,0.0000,31.2814,122.8131],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_145;
      nLastStroke := 145;
    ENDIF
    ! stroke 146: source stroke 29, grey70
    IF nLastStroke < 146 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[222.790,187.295,15.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[17.3656,23.8496,34.3934,0.0000,31.7570,123.1628],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_146;
      nLastStroke := 146;
    ENDIF
    ! stroke 147: source stroke 29, grey70
    IF nLastStroke < 147 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[17.1672,24.7081,33.1003,0.0000,32.1916,122.9645],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_147;
      nLastStroke := 147;
    ENDIF
    ! stroke 148: source stroke 29, grey70
    IF nLastStroke < 148 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[220.607,176.110,15.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.4458,25.4647,31.9516,0.0000,32.5837,122.2430],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_148;
      nLastStroke := 148;
    ENDIF
    ! stroke 149: source stroke 24, grey70
    IF nLastStroke < 149 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-0.7102,28.9745,26.5175,0.0000,34.5080,114.8823],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_149;
      nLastStroke := 149;
    ENDIF
    ! stroke 150: source stroke 24, grey70
    IF nLastStroke < 150 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-2.2644,28.2096,27.7159,0.0000,34.0745,113.3281],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_150;
      nLastStroke := 150;
    ENDIF
    ! stroke 151: source stroke 24, grey70
    IF nLastStroke < 151 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-3.1342,26.9807,29.6251,0.0000,33.3942,112.4583],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_151;
      nLastStroke := 151;
    ENDIF
    ! stroke 152: source stroke 24, grey70
    IF nLastStroke < 152 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-3.2963,25.2569,32.2680,0.0000,32.4752,112.2962],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_152;
      nLastStroke := 152;
    ENDIF
    ! stroke 153: source stroke 30, grey30
    IF nLastStroke < 153 THEN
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
      MoveAbsJ [[7.6790,27.6253,28.6261,0.0000,33.7485,131.8343],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_153;
      nLastStroke := 153;
    ENDIF
    ! stroke 154: source stroke 30, grey30
    IF nLastStroke < 154 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[8.1277,25.9493,31.2114,0.0000,32.8393,132.2831],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_154;
      nLastStroke := 154;
    ENDIF
    ! stroke 155: source stroke 30, grey30
    IF nLastStroke < 155 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[7.6984,24.5095,33.4005,0.0000,32.0901,131.8538],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_155;
      nLastStroke := 155;
    ENDIF
    ! stroke 156: source stroke 30, grey30
    IF nLastStroke < 156 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[6.3243,23.3234,35.1804,0.0000,31.4962,130.4797],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_156;
      nLastStroke := 156;
    ENDIF
    ! stroke 157: source stroke 27, grey30
    IF nLastStroke < 157 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[6.8188,35.9192,15.3186,0.0000,38.7623,74.1834],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_157;
      nLastStroke := 157;
    ENDIF
    ! stroke 158: source stroke 27, grey30
    IF nLastStroke < 158 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[5.7425,34.6267,17.4428,0.0000,37.9305,73.1071],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_158;
      nLastStroke := 158;
    ENDIF
    ! stroke 159: source stroke 27, grey30
    IF nLastStroke < 159 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[4.4279,34.2358,18.0820,0.0000,37.6822,71.7924],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_159;
      nLastStroke := 159;
    ENDIF
    ! stroke 160: source stroke 27, grey30
    IF nLastStroke < 160 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[2.9245,34.7550,17.2327,0.0000,38.0123,134.8013],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_160;
      nLastStroke := 160;
    ENDIF
    ! stroke 161: source stroke 33, grey30
    IF nLastStroke < 161 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[66.948,0.100,15.000],[0.00000000,0.83098225,-0.55629894,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.6239,54.9282,-17.4624,0.0000,52.5342,150.9766],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_161;
      nLastStroke := 161;
    ENDIF
    ! stroke 162: source stroke 33, grey30
    IF nLastStroke < 162 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-7.4667,55.1341,-17.8296,0.0000,52.6955,149.0703],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_162;
      nLastStroke := 162;
    ENDIF
    ! stroke 163: source stroke 33, grey30
    IF nLastStroke < 163 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[51.845,0.100,15.000],[0.00000000,0.84311420,-0.53773455,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.3255,55.3713,-18.2529,0.0000,52.8816,146.7336],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_163;
      nLastStroke := 163;
    ENDIF
    ! stroke 164: source stroke 33, grey30
    IF nLastStroke < 164 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[43.074,0.100,15.000],[0.00000000,0.86069950,-0.50911331,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.3072,55.6774,-18.7994,0.0000,53.1220,141.9024],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_164;
      nLastStroke := 164;
    ENDIF
    ! stroke 165: source stroke 42, grey50
    IF nLastStroke < 165 THEN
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
      MoveAbsJ [[-14.5786,51.3557,-11.1249,0.0000,49.7692,125.9320],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_165;
      nLastStroke := 165;
    ENDIF
    ! stroke 166: source stroke 42, grey50
    IF nLastStroke < 166 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[1.814,36.596,15.000],[0.00000000,0.90441588,-0.42665198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.8866,49.8969,-8.5566,0.0000,48.6596,125.6240],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_166;
      nLastStroke := 166;
    ENDIF
    ! stroke 167: source stroke 42, grey50
    IF nLastStroke < 167 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-14.5830,48.4728,-6.0609,0.0000,47.5881,125.9275],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_167;
      nLastStroke := 167;
    ENDIF
    ! stroke 168: source stroke 37, grey50
    IF nLastStroke < 168 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.4890,54.1855,-16.1397,0.0000,51.9542,207.9307],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_168;
      nLastStroke := 168;
    ENDIF
    ! stroke 169: source stroke 37, grey50
    IF nLastStroke < 169 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-0.7443,54.1908,-16.1491,0.0000,51.9583,205.9559],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_169;
      nLastStroke := 169;
    ENDIF
    ! stroke 170: source stroke 37, grey50
    IF nLastStroke < 170 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-1.9837,54.2476,-16.2502,0.0000,52.0025,204.4727],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_170;
      nLastStroke := 170;
    ENDIF
    ! stroke 171: source stroke 37, grey50
    IF nLastStroke < 171 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-3.2279,54.3569,-16.4446,0.0000,52.0878,202.9269],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_171;
      nLastStroke := 171;
    ENDIF
    ! stroke 172: source stroke 36, grey50
    IF nLastStroke < 172 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-13.8564,50.3063,-9.2760,0.0000,48.9698,240.2412],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_172;
      nLastStroke := 172;
    ENDIF
    ! stroke 173: source stroke 36, grey50
    IF nLastStroke < 173 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-14.9617,50.7659,-10.0850,0.0000,49.3191,238.7892],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_173;
      nLastStroke := 173;
    ENDIF
    ! stroke 174: source stroke 36, grey50
    IF nLastStroke < 174 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-16.0051,44.8058,0.3066,0.0000,44.8876,241.4696],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_174;
      nLastStroke := 174;
    ENDIF
    ! stroke 175: source stroke 36, grey50
    IF nLastStroke < 175 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-16.9605,40.3635,7.8931,0.0000,41.7434,126.9072],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_175;
      nLastStroke := 175;
    ENDIF
    ! stroke 176: source stroke 39, grey50
    IF nLastStroke < 176 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[81.883,164.381,15.000],[0.00000000,0.88331909,-0.46877221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.3206,25.5723,31.7875,0.0000,32.6402,138.5886],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_176;
      nLastStroke := 176;
    ENDIF
    ! stroke 177: source stroke 39, grey50
    IF nLastStroke < 177 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-6.1892,26.9209,29.7174,0.0000,33.3617,139.7200],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_177;
      nLastStroke := 177;
    ENDIF
    ! stroke 178: source stroke 39, grey50
    IF nLastStroke < 178 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[87.911,145.914,15.000],[0.00000000,0.88331909,-0.46877221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-5.9798,28.4043,27.4116,0.0000,34.1841,139.9295],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_178;
      nLastStroke := 178;
    ENDIF
    ! stroke 179: source stroke 39, grey50
    IF nLastStroke < 179 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-6.6239,30.0157,24.8741,0.0000,35.1102,203.7977],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_179;
      nLastStroke := 179;
    ENDIF
    ! stroke 180: source stroke 41, grey50
    IF nLastStroke < 180 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.816,170.289,15.000],[0.00000000,0.70144055,-0.71272797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-20.6387,27.8096,28.3396,0.0000,33.8508,160.2759],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_180;
      nLastStroke := 180;
    ENDIF
    ! stroke 181: source stroke 41, grey50
    IF nLastStroke < 181 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-20.1166,29.5527,25.6066,0.0000,34.8407,161.0349],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_181;
      nLastStroke := 181;
    ENDIF
    ! stroke 182: source stroke 41, grey50
    IF nLastStroke < 182 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,146.519,15.000],[0.00000000,0.69966752,-0.71446859,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-19.4605,31.4531,22.5836,0.0000,35.9633,161.7388],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_182;
      nLastStroke := 182;
    ENDIF
    ! stroke 183: source stroke 34, grey50
    IF nLastStroke < 183 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-13.9684,37.8033,12.1926,0.0000,40.0041,216.9311],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_183;
      nLastStroke := 183;
    ENDIF
    ! stroke 184: source stroke 34, grey50
    IF nLastStroke < 184 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-12.4988,38.1263,11.6533,0.0000,40.2204,218.4006],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_184;
      nLastStroke := 184;
    ENDIF
    ! stroke 185: source stroke 34, grey50
    IF nLastStroke < 185 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-11.2756,37.6180,12.5014,0.0000,39.8806,219.6238],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_185;
      nLastStroke := 185;
    ENDIF
    ! stroke 186: source stroke 34, grey50
    IF nLastStroke < 186 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-10.2588,36.2713,14.7368,0.0000,38.9918,220.6407],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_186;
      nLastStroke := 186;
    ENDIF
    ! stroke 187: source stroke 38, grey50
    IF nLastStroke < 187 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[2.0283,31.9691,21.7555,0.0000,36.2754,188.5436],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_207;
      nLastStroke := 207;
    ENDIF
    ! stroke 208: source stroke 32, grey30
    IF nLastStroke < 208 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[2.3370,30.2491,24.5039,0.0000,35.2470,188.8524],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_208;
      nLastStroke := 208;
    ENDIF
    ! stroke 209: source stroke 32, grey30
    IF nLastStroke < 209 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[3.3115,29.1238,26.2826,0.0000,34.5936,189.8268],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_209;
      nLastStroke := 209;
    ENDIF
    ! stroke 210: source stroke 32, grey30
    IF nLastStroke < 210 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[4.9602,28.6197,27.0743,0.0000,34.3060,191.4756],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_210;
      nLastStroke := 210;
    ENDIF
    ! stroke 211: source stroke 82, grey10
    IF nLastStroke < 211 THEN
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
        GoEntry [[237.861,21.295,15.000],[0.00000000,0.71710702,-0.69696307,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.2660,52.4391,-13.0400,0.0000,50.6009,191.6337],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_214;
      nLastStroke := 214;
    ENDIF
    ! stroke 215: source stroke 239, grey10
    IF nLastStroke < 215 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[243.147,18.696,15.000],[0.00000000,0.71710702,-0.69696307,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.7919,53.2432,-14.4652,0.0000,51.2220,192.1596],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[13.7065,47.7698,-4.8334,0.0000,47.0637,186.4030],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_221;
      nLastStroke := 221;
    ENDIF
    ! stroke 222: source stroke 70, grey10
    IF nLastStroke < 222 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[246.144,0.100,15.000],[0.00000000,0.88793937,-0.45996052,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.6222,57.5030,-22.0680,0.0000,54.5650,158.3914],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_222;
      nLastStroke := 222;
    ENDIF
    ! stroke 223: source stroke 70, grey10
    IF nLastStroke < 223 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[238.975,0.100,15.000],[0.00000000,0.88793941,-0.45996044,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.8436,57.1114,-21.3657,0.0000,54.2543,157.6128],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[14.7895,50.2239,-9.1312,0.0000,48.9073,130.5482],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-16.2777,37.2468,13.1193,0.0000,39.6339,136.3420],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-11.7965,50.7119,-9.9899,0.0000,49.2780,105.7622],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_248;
      nLastStroke := 248;
    ENDIF
    ! stroke 249: source stroke 44, grey50
    IF nLastStroke < 249 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[121.408,26.468,15.000],[0.00000000,0.97246051,-0.23306771,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.4346,48.7140,-6.4827,0.0000,47.7687,116.5209],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_249;
      nLastStroke := 249;
    ENDIF
    ! stroke 250: source stroke 44, grey50
    IF nLastStroke < 250 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-6.5318,40.4483,7.7497,0.0000,41.8020,206.1558],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
      MoveAbsJ [[11.4039,25.2807,32.2317,0.0000,32.4876,168.6259],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_259;
      nLastStroke := 259;
    ENDIF
    ! stroke 260: source stroke 46, grey50
    IF nLastStroke < 260 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[199.111,170.927,15.000],[0.00000000,0.83281510,-0.55355127,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.6919,25.4019,32.0472,0.0000,32.5509,169.9139],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        GoEntry [[80.018,249.900,15.000],[0.00000000,0.75921829,-0.65083607,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.1960,11.6977,51.3275,0.0000,26.9748,161.0133],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_270;
      nLastStroke := 270;
    ENDIF
    ! stroke 271: source stroke 53, grey70
    IF nLastStroke < 271 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        GoEntry [[249.900,165.847,15.000],[0.00000000,0.76610992,-0.64270957,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[20.4948,28.5184,27.2329,0.0000,34.2486,190.4831],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_285;
      nLastStroke := 285;
    ENDIF
  ENDPROC
  PROC Stroke_135()
    MoveL [[225.966,146.051,6.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.966,146.051,5.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.966,146.051,0.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[218.527,143.106,-5.000],[0.00000000,0.95123203,-0.30847629,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.559,139.160,-5.000],[0.00000000,0.95199644,-0.30610909,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.441,134.534,-5.000],[0.00000000,0.95610459,-0.29302561,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.023,129.734,-5.000],[0.00000000,0.96170569,-0.27408421,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.302,124.755,-5.000],[0.00000000,0.96747971,-0.25294865,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.279,119.596,-5.000],[0.00000000,0.97257948,-0.23257076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.029,116.947,-5.000],[0.00000000,0.97622655,-0.21675267,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.953,114.251,-5.000],[0.00000000,0.97914025,-0.20318558,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.052,111.508,-5.000],[0.00000000,0.98200823,-0.18883812,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.325,108.717,-5.000],[0.00000000,0.98480366,-0.17367137,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.774,105.877,-5.000],[0.00000000,0.98749526,-0.15764871,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.397,102.987,-5.000],[0.00000000,0.99004698,-0.14073725,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.197,100.047,-5.000],[0.00000000,0.99241788,-0.12290955,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.172,97.057,-5.000],[0.00000000,0.99456207,-0.10414555,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.326,94.015,-5.000],[0.00000000,0.99642901,-0.08443478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.657,90.921,-5.000],[0.00000000,0.99760845,-0.06911859,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.825,82.658,-5.000],[0.00000000,0.99781110,-0.06612870,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.728,76.493,0.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.728,76.493,5.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.728,76.493,6.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.728,76.493,15.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_136()
    MoveL [[217.482,152.721,6.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[217.482,152.721,5.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[217.482,152.721,0.000],[0.00000000,0.95065779,-0.31024145,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.043,149.777,-5.000],[0.00000000,0.95146643,-0.30775256,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.127,147.830,-5.000],[0.00000000,0.95199735,-0.30610628,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.703,143.077,-5.000],[0.00000000,0.95610659,-0.29301909,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.950,138.122,-5.000],[0.00000000,0.96170814,-0.27407564,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.867,132.958,-5.000],[0.00000000,0.96748265,-0.25293740,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.450,127.573,-5.000],[0.00000000,0.97258147,-0.23256243,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.992,124.794,-5.000],[0.00000000,0.97622747,-0.21674853,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.700,121.956,-5.000],[0.00000000,0.97914122,-0.20318089,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.576,119.056,-5.000],[0.00000000,0.98200925,-0.18883283,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.619,116.092,-5.000],[0.00000000,0.98480471,-0.17366544,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.831,113.063,-5.000],[0.00000000,0.98749631,-0.15764210,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.212,109.965,-5.000],[0.00000000,0.99004802,-0.14072997,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.765,106.799,-5.000],[0.00000000,0.99241886,-0.12290160,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.490,103.561,-5.000],[0.00000000,0.99456297,-0.10413696,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.391,100.249,-5.000],[0.00000000,0.99642978,-0.08442565,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.470,96.863,-5.000],[0.00000000,0.99760877,-0.06911391,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.101,92.787,-5.000],[0.00000000,0.99775041,-0.06703817,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.003,86.622,0.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[118.003,86.622,5.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.003,86.622,6.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.003,86.622,15.000],[0.00000000,0.99795648,-0.06389724,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_137()
    MoveL [[127.221,134.206,6.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.221,134.206,5.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.221,134.206,0.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.135,139.588,-4.555],[0.00000000,0.99608990,-0.08834542,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[132.615,140.114,-5.000],[0.00000000,0.99624677,-0.08655848,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[136.180,144.020,-5.000],[0.00000000,0.99731133,-0.07328101,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.065,146.353,-5.000],[0.00000000,0.99858309,-0.05321481,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.950,148.687,-5.000],[0.00000000,0.99943595,-0.03358253,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.281,151.573,-5.000],[0.00000000,0.99982311,-0.01880800,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.612,154.458,-5.000],[0.00000000,0.99998958,-0.00456509,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.942,157.344,-5.000],[0.00000000,0.99995760,0.00920833,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.273,160.229,-5.000],[0.00000000,0.99974542,0.02256329,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.935,166.000,-5.000],[0.00000000,0.99883861,0.04818124,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.596,171.771,-5.000],[0.00000000,0.99736426,0.07255704,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.382,175.307,-5.000],[0.00000000,0.99620923,0.08698954,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.167,178.842,-5.000],[0.00000000,0.99487836,0.10107941,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.953,182.378,-5.000],[0.00000000,0.99338214,0.11485612,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.739,185.913,-5.000],[0.00000000,0.99172955,0.12834523,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.524,189.449,-5.000],[0.00000000,0.98992838,0.14156909,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.310,192.984,-5.000],[0.00000000,0.98798537,0.15454740,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.882,200.056,-5.000],[0.00000000,0.98369674,0.17983525,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.390,207.220,-5.000],[0.00000000,0.97967396,0.20059642,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.898,214.384,-5.000],[0.00000000,0.97534168,0.22070027,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.406,221.547,-5.000],[0.00000000,0.97071629,0.24022883,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.914,228.711,-5.000],[0.00000000,0.96580990,0.25925130,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[203.038,228.874,-4.872],[0.00000000,0.96569567,0.25967649,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[208.075,234.824,0.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.075,234.824,5.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.075,234.824,6.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.075,234.824,15.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_138()
    MoveL [[116.671,136.480,6.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.671,136.480,5.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.671,136.480,0.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[122.065,142.389,-5.000],[0.00000000,0.99631769,-0.08573835,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.293,150.307,-5.000],[0.00000000,0.99661225,-0.08224366,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.205,153.658,-5.000],[0.00000000,0.99803523,-0.06265530,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.117,157.009,-5.000],[0.00000000,0.99903191,-0.04399150,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.029,160.360,-5.000],[0.00000000,0.99965907,-0.02611005,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.941,163.711,-5.000],[0.00000000,0.99996038,-0.00890168,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.853,167.062,-5.000],[0.00000000,0.99997020,0.00771971,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.765,170.413,-5.000],[0.00000000,0.99971618,0.02382340,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.677,173.764,-5.000],[0.00000000,0.99922091,0.03946613,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.590,177.116,-5.000],[0.00000000,0.99850311,0.05469505,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.488,180.536,-5.000],[0.00000000,0.99760515,0.06916622,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.387,183.957,-5.000],[0.00000000,0.99652469,0.08329792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.286,187.378,-5.000],[0.00000000,0.99527274,0.09711941,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.184,190.799,-5.000],[0.00000000,0.99385876,0.11065609,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.083,194.220,-5.000],[0.00000000,0.99229094,0.12393014,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.982,197.641,-5.000],[0.00000000,0.99057642,0.13696114,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.779,204.483,-5.000],[0.00000000,0.98673136,0.16236141,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.550,211.464,-5.000],[0.00000000,0.98264511,0.18549554,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.321,218.445,-5.000],[0.00000000,0.97813901,0.20795209,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.092,225.427,-5.000],[0.00000000,0.97323510,0.22981174,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.863,232.408,-5.000],[0.00000000,0.96795019,0.25114225,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.790,234.685,-5.000],[0.00000000,0.96814840,0.25037708,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.958,240.791,0.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[205.958,240.791,5.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.958,240.791,6.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.958,240.791,15.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_139()
    MoveL [[109.785,142.767,6.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[109.785,142.767,5.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[109.785,142.767,0.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[115.178,148.676,-5.000],[0.00000000,0.99597836,-0.08959416,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.407,156.593,-5.000],[0.00000000,0.99582642,-0.09126740,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.429,159.827,-5.000],[0.00000000,0.99734579,-0.07281057,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.451,163.060,-5.000],[0.00000000,0.99847106,-0.05527696,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.473,166.293,-5.000],[0.00000000,0.99925769,-0.03852369,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.495,169.527,-5.000],[0.00000000,0.99974817,-0.02244088,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.517,172.760,-5.000],[0.00000000,0.99997590,-0.00694188,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.539,175.993,-5.000],[0.00000000,0.99996765,0.00804308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.561,179.227,-5.000],[0.00000000,0.99974524,0.02257122,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.583,182.460,-5.000],[0.00000000,0.99932669,0.03669012,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.595,185.766,-5.000],[0.00000000,0.99868852,0.05119799,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.606,189.073,-5.000],[0.00000000,0.99786111,0.06536971,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.618,192.379,-5.000],[0.00000000,0.99685602,0.07923430,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.630,195.685,-5.000],[0.00000000,0.99568319,0.09281698,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.642,198.991,-5.000],[0.00000000,0.99435122,0.10613979,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.653,202.297,-5.000],[0.00000000,0.99286760,0.11922214,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.677,208.910,-5.000],[0.00000000,0.98947083,0.14473244,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.679,215.668,-5.000],[0.00000000,0.98541903,0.17014505,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.682,222.426,-5.000],[0.00000000,0.98082944,0.19486820,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.685,229.184,-5.000],[0.00000000,0.97572956,0.21897906,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.687,235.942,-5.000],[0.00000000,0.97014086,0.24254220,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.614,238.219,-5.000],[0.00000000,0.96974670,0.24411336,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.783,244.325,0.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[201.783,244.325,5.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.783,244.325,6.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.783,244.325,15.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_140()
    MoveL [[106.561,153.067,6.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.561,153.067,5.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.561,153.067,0.000],[0.00000000,0.99608990,-0.08834542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[111.955,158.975,-5.000],[0.00000000,0.99542354,-0.09556135,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.520,162.880,-5.000],[0.00000000,0.99495439,-0.10032824,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.652,165.996,-5.000],[0.00000000,0.99654894,-0.08300729,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.784,169.111,-5.000],[0.00000000,0.99777917,-0.06660876,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.916,172.227,-5.000],[0.00000000,0.99869921,-0.05098917,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.048,175.343,-5.000],[0.00000000,0.99935042,-0.03603814,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.180,178.458,-5.000],[0.00000000,0.99976521,-0.02166854,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.312,181.574,-5.000],[0.00000000,0.99996950,-0.00781016,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.444,184.689,-5.000],[0.00000000,0.99998435,0.00559459,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.576,187.805,-5.000],[0.00000000,0.99982712,0.01859365,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.701,190.996,-5.000],[0.00000000,0.99945085,0.03313599,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.826,194.188,-5.000],[0.00000000,0.99887857,0.04734563,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.951,197.379,-5.000],[0.00000000,0.99812237,0.06125137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.075,200.571,-5.000],[0.00000000,0.99719269,0.07487823,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.200,203.762,-5.000],[0.00000000,0.99609853,0.08824807,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.325,206.954,-5.000],[0.00000000,0.99484776,0.10138015,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.574,213.337,-5.000],[0.00000000,0.99190303,0.12699752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.136,219.167,-5.000],[0.00000000,0.98890386,0.14855691,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.698,224.997,-5.000],[0.00000000,0.98551697,0.16957681,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.259,230.826,-5.000],[0.00000000,0.98176188,0.19011471,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.821,236.656,-5.000],[0.00000000,0.97765419,0.21021963,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.370,239.328,-5.000],[0.00000000,0.97255799,0.23266060,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[190.512,239.476,-4.872],[0.00000000,0.97226109,0.23389820,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[193.030,242.451,-2.436],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.548,245.427,0.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[195.548,245.427,5.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.548,245.427,6.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.548,245.427,15.000],[0.00000000,0.96867701,0.24832409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_141()
    MoveL [[215.089,249.900,6.000],[0.00000000,0.99143415,0.13060755,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.089,249.900,5.000],[0.00000000,0.99143415,0.13060755,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.089,249.900,0.000],[0.00000000,0.99143415,0.13060755,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[213.862,245.947,-2.587],[0.00000000,0.99061990,0.13664634,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.808,242.233,-5.000],[0.00000000,0.98964384,0.14354469,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.753,238.517,-5.000],[0.00000000,0.98861914,0.15044000,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.729,230.430,-5.000],[0.00000000,0.98629321,0.16500215,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.796,221.693,-5.000],[0.00000000,0.98406256,0.17782262,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.961,212.312,-5.000],[0.00000000,0.98194252,0.18917953,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.226,202.293,-5.000],[0.00000000,0.97993888,0.19929822,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.595,191.640,-5.000],[0.00000000,0.97805170,0.20836236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.069,180.358,-5.000],[0.00000000,0.97627762,0.21652255,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.651,168.448,-5.000],[0.00000000,0.97500369,0.22218866,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.064,163.193,-5.000],[0.00000000,0.97484054,0.22290339,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.177,155.242,0.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[198.177,155.242,5.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.177,155.242,6.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.177,155.242,15.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_142()
    MoveL [[205.346,249.900,6.000],[0.00000000,0.99238682,0.12316006,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.346,249.900,5.000],[0.00000000,0.99238682,0.12316006,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.346,249.900,0.000],[0.00000000,0.99238682,0.12316006,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.937,248.649,-0.823],[0.00000000,0.99112667,0.13292072,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[203.112,242.219,-5.000],[0.00000000,0.98906398,0.14748709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[202.742,240.919,-5.000],[0.00000000,0.98862061,0.15043035,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[200.651,232.565,-5.000],[0.00000000,0.98629430,0.16499560,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.667,223.592,-5.000],[0.00000000,0.98406338,0.17781809,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.790,214.000,-5.000],[0.00000000,0.98194313,0.18917633,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.023,203.792,-5.000],[0.00000000,0.97993935,0.19929594,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.365,192.969,-5.000],[0.00000000,0.97805205,0.20836070,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.819,181.532,-5.000],[0.00000000,0.97627789,0.21652132,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.384,169.483,-5.000],[0.00000000,0.97500381,0.22218814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.194,158.828,-5.000],[0.00000000,0.97476879,0.22321694,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.307,150.877,0.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.307,150.877,5.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.307,150.877,6.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.307,150.877,15.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_143()
    MoveL [[195.629,249.900,6.000],[0.00000000,0.99005463,0.14068346,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.629,249.900,5.000],[0.00000000,0.99005463,0.14068346,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.629,249.900,0.000],[0.00000000,0.99005463,0.14068346,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.732,243.320,-4.280],[0.00000000,0.98877149,0.14943539,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[193.452,242.202,-5.000],[0.00000000,0.98846428,0.15145418,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[191.574,234.701,-5.000],[0.00000000,0.98629534,0.16498943,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.537,225.491,-5.000],[0.00000000,0.98406416,0.17781377,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.619,215.688,-5.000],[0.00000000,0.98194372,0.18917327,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.819,205.291,-5.000],[0.00000000,0.97993980,0.19929373,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.136,194.297,-5.000],[0.00000000,0.97805240,0.20835908,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.568,182.706,-5.000],[0.00000000,0.97627815,0.21652013,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.116,170.517,-5.000],[0.00000000,0.97500393,0.22218763,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.927,159.863,-5.000],[0.00000000,0.97476884,0.22321672,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.039,151.912,0.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.039,151.912,5.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[179.039,151.912,6.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[179.039,151.912,15.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_144()
    MoveL [[185.937,249.900,6.000],[0.00000000,0.99021637,0.13954049,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.937,249.900,5.000],[0.00000000,0.99021637,0.13954049,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.937,249.900,0.000],[0.00000000,0.99021637,0.13954049,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[184.722,245.721,-2.720],[0.00000000,0.98885809,0.14886124,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.836,242.182,-5.000],[0.00000000,0.98786927,0.15528783,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.497,236.836,-5.000],[0.00000000,0.98629631,0.16498360,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.408,227.390,-5.000],[0.00000000,0.98406490,0.17780966,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.449,217.376,-5.000],[0.00000000,0.98194429,0.18917033,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.615,206.790,-5.000],[0.00000000,0.97994023,0.19929159,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.906,195.626,-5.000],[0.00000000,0.97805273,0.20835751,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.318,183.881,-5.000],[0.00000000,0.97627841,0.21651896,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.849,171.552,-5.000],[0.00000000,0.97500404,0.22218713,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.262,166.297,-5.000],[0.00000000,0.97484075,0.22290247,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.375,158.346,0.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[170.375,158.346,5.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[170.375,158.346,6.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[170.375,158.346,15.000],[0.00000000,0.97459271,0.22398448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_145()
    MoveL [[219.120,192.454,6.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.120,192.454,5.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.120,192.454,0.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[211.356,191.747,-4.872],[0.00000000,0.98879132,-0.14930413,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[211.152,191.738,-5.000],[0.00000000,0.98869403,-0.14994706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[204.937,191.472,-5.000],[0.00000000,0.98552143,-0.16955091,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.722,191.207,-5.000],[0.00000000,0.98192717,-0.18925919,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.737,190.931,-5.000],[0.00000000,0.97916088,-0.20308614,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.751,190.656,-5.000],[0.00000000,0.97615161,-0.21708992,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.096,190.375,-5.000],[0.00000000,0.97291098,-0.23118006,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.440,190.094,-5.000],[0.00000000,0.96939940,-0.24548890,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.113,189.807,-5.000],[0.00000000,0.96563331,-0.25990829,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.787,189.520,-5.000],[0.00000000,0.96155850,-0.27460018,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.786,189.227,-5.000],[0.00000000,0.95719791,-0.28943422,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.786,188.934,-5.000],[0.00000000,0.95247634,-0.30461257,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.110,188.634,-5.000],[0.00000000,0.94742536,-0.31997685,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.434,188.334,-5.000],[0.00000000,0.94193839,-0.33578575,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.079,188.026,-5.000],[0.00000000,0.93605796,-0.35184583,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.723,187.718,-5.000],[0.00000000,0.92962812,-0.36849907,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.684,187.402,-5.000],[0.00000000,0.92270360,-0.38551013,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.644,187.085,-5.000],[0.00000000,0.91504470,-0.40335244,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.914,186.757,-5.000],[0.00000000,0.90659015,-0.42201220,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.185,186.430,-5.000],[0.00000000,0.90630276,-0.42262905,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.503,185.750,-5.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[115.985,185.469,-5.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[108.118,184.016,0.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[108.118,184.016,5.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[108.118,184.016,6.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[108.118,184.016,15.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_146()
    MoveL [[222.790,187.295,6.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.790,187.295,5.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.790,187.295,0.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.823,186.569,-5.000],[0.00000000,0.99015395,-0.13998271,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.852,186.299,-5.000],[0.00000000,0.99001846,-0.14093772,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.571,185.817,-5.000],[0.00000000,0.98768042,-0.15648445,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.291,185.335,-5.000],[0.00000000,0.98506729,-0.17216975,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.346,184.849,-5.000],[0.00000000,0.98263259,-0.18556184,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.401,184.362,-5.000],[0.00000000,0.97997154,-0.19913761,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.792,183.871,-5.000],[0.00000000,0.97710603,-0.21275292,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.182,183.379,-5.000],[0.00000000,0.97398899,-0.22659533,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.908,182.883,-5.000],[0.00000000,0.97065041,-0.24049486,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.634,182.387,-5.000],[0.00000000,0.96702609,-0.25467734,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.694,181.885,-5.000],[0.00000000,0.96315660,-0.26894119,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.754,181.384,-5.000],[0.00000000,0.95895373,-0.28356260,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.148,180.877,-5.000],[0.00000000,0.95447172,-0.29830141,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.542,180.370,-5.000],[0.00000000,0.94958753,-0.31350204,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.268,179.858,-5.000],[0.00000000,0.94437238,-0.32887810,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.993,179.346,-5.000],[0.00000000,0.93865035,-0.34487030,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.050,178.828,-5.000],[0.00000000,0.93251155,-0.36114014,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.107,178.310,-5.000],[0.00000000,0.92569399,-0.37827324,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.493,177.785,-5.000],[0.00000000,0.91939016,-0.39334684,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.878,177.260,-5.000],[0.00000000,0.91218846,-0.40977094,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.336,175.313,-5.000],[0.00000000,0.91442897,-0.40474640,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.469,173.860,0.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[104.469,173.860,5.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[104.469,173.860,6.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[104.469,173.860,15.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_147()
    MoveL [[223.286,181.847,6.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.286,181.847,5.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.286,181.847,0.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[215.318,181.121,-5.000],[0.00000000,0.99100261,-0.13384256,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.348,180.851,-5.000],[0.00000000,0.99118194,-0.13250800,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.859,179.464,-5.000],[0.00000000,0.98792924,-0.15490586,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.955,178.766,-5.000],[0.00000000,0.98581480,-0.16783678,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.051,178.069,-5.000],[0.00000000,0.98349087,-0.18095774,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.488,177.367,-5.000],[0.00000000,0.98098901,-0.19406330,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.925,176.665,-5.000],[0.00000000,0.97825542,-0.20740377,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.703,175.959,-5.000],[0.00000000,0.97533353,-0.22073629,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.481,175.253,-5.000],[0.00000000,0.97214951,-0.23436155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.602,174.544,-5.000],[0.00000000,0.96876248,-0.24799044,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.722,173.834,-5.000],[0.00000000,0.96507076,-0.26198938,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.186,173.120,-5.000],[0.00000000,0.96115420,-0.27601198,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.649,172.407,-5.000],[0.00000000,0.95687112,-0.29051275,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.457,171.690,-5.000],[0.00000000,0.95232841,-0.30507475,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.264,170.974,-5.000],[0.00000000,0.94732459,-0.32027508,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.417,170.254,-5.000],[0.00000000,0.94200008,-0.33561265,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.570,169.534,-5.000],[0.00000000,0.93605825,-0.35184507,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.071,168.812,-5.000],[0.00000000,0.92767283,-0.37339406,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.572,168.090,-5.000],[0.00000000,0.91816061,-0.39620839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.029,166.143,-5.000],[0.00000000,0.91697378,-0.39894748,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.162,164.690,0.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[106.162,164.690,5.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.162,164.690,6.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.162,164.690,15.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_148()
    MoveL [[220.607,176.110,6.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[220.607,176.110,5.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[220.607,176.110,0.000],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[216.726,175.756,-2.436],[0.00000000,0.99051277,-0.13742069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.844,175.403,-4.872],[0.00000000,0.99227789,-0.12403460,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[212.641,175.374,-5.000],[0.00000000,0.99230711,-0.12380068,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[208.987,174.841,-5.000],[0.00000000,0.99282145,-0.11960585,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.427,173.593,-5.000],[0.00000000,0.99049992,-0.13751330,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.701,171.775,-5.000],[0.00000000,0.98669150,-0.16260344,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.667,169.951,-5.000],[0.00000000,0.98217364,-0.18797593,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.498,169.035,-5.000],[0.00000000,0.97965289,-0.20069933,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.329,168.120,-5.000],[0.00000000,0.97689399,-0.21372445,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.510,167.202,-5.000],[0.00000000,0.97397412,-0.22665923,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.690,166.284,-5.000],[0.00000000,0.97077892,-0.23997560,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.223,165.364,-5.000],[0.00000000,0.96741476,-0.25319693,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.757,164.444,-5.000],[0.00000000,0.96372100,-0.26691166,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.646,163.522,-5.000],[0.00000000,0.95984410,-0.28053395,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.534,162.601,-5.000],[0.00000000,0.95555422,-0.29481543,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.784,161.680,-5.000],[0.00000000,0.95105264,-0.30902892,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.033,160.759,-5.000],[0.00000000,0.94599971,-0.32416746,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.649,159.839,-5.000],[0.00000000,0.94044133,-0.33995604,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[127.957,159.380,-5.000],[0.00000000,0.93262182,-0.36085529,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[126.265,158.920,-5.000],[0.00000000,0.92416691,-0.38198890,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[122.817,158.283,-5.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[121.065,157.960,-5.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[113.198,156.507,0.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[113.198,156.507,5.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[113.198,156.507,6.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[113.198,156.507,15.000],[0.00000000,0.91608283,-0.40098909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_149()
    MoveL [[120.543,140.461,6.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[120.543,140.461,5.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[120.543,140.461,0.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.316,144.719,-5.000],[0.00000000,0.97501663,-0.22213190,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.793,147.533,-5.000],[0.00000000,0.97491908,-0.22255965,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.458,153.548,-5.000],[0.00000000,0.97413372,-0.22597233,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.624,159.131,-5.000],[0.00000000,0.97296930,-0.23093451,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.286,164.281,-5.000],[0.00000000,0.97162492,-0.23652698,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.443,168.997,-5.000],[0.00000000,0.97005734,-0.24287600,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.090,173.276,-5.000],[0.00000000,0.96820884,-0.25014324,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.220,177.117,-5.000],[0.00000000,0.96600087,-0.25853881,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.825,180.517,-5.000],[0.00000000,0.96332420,-0.26834026,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.895,183.476,-5.000],[0.00000000,0.96097368,-0.27663980,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.677,185.733,-5.000],[0.00000000,0.96062798,-0.27783789,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.912,189.147,0.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.912,189.147,5.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.912,189.147,6.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.912,189.147,15.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_150()
    MoveL [[110.981,145.465,6.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[110.981,145.465,5.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[110.981,145.465,0.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[117.754,149.722,-5.000],[0.00000000,0.97505937,-0.22194417,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.831,155.428,-5.000],[0.00000000,0.97491902,-0.22255988,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.568,161.488,-5.000],[0.00000000,0.97413359,-0.22597288,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.814,167.120,-5.000],[0.00000000,0.97296911,-0.23093529,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.569,172.325,-5.000],[0.00000000,0.97162464,-0.23652812,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.831,177.101,-5.000],[0.00000000,0.97005692,-0.24287770,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.599,181.448,-5.000],[0.00000000,0.96820817,-0.25014585,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.871,185.365,-5.000],[0.00000000,0.96599976,-0.25854295,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.644,188.853,-5.000],[0.00000000,0.96332230,-0.26834707,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.915,191.909,-5.000],[0.00000000,0.96097246,-0.27664406,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.610,196.484,-5.000],[0.00000000,0.96047519,-0.27836560,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.845,199.899,0.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.845,199.899,5.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.845,199.899,6.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.845,199.899,15.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_151()
    MoveL [[106.019,153.360,6.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.019,153.360,5.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.019,153.360,0.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[112.792,157.617,-5.000],[0.00000000,0.97505935,-0.22194427,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.869,163.322,-5.000],[0.00000000,0.97491897,-0.22256010,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.677,169.427,-5.000],[0.00000000,0.97413347,-0.22597342,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.005,175.109,-5.000],[0.00000000,0.97296893,-0.23093606,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.851,180.368,-5.000],[0.00000000,0.97162437,-0.23652923,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.219,185.205,-5.000],[0.00000000,0.97005651,-0.24287935,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.109,189.620,-5.000],[0.00000000,0.96820752,-0.25014836,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.523,193.614,-5.000],[0.00000000,0.96599871,-0.25854690,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.463,197.188,-5.000],[0.00000000,0.96332051,-0.26835349,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.935,200.341,-5.000],[0.00000000,0.96097131,-0.27664805,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.630,204.917,-5.000],[0.00000000,0.96047470,-0.27836730,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.865,208.332,0.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[203.865,208.332,5.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.865,208.332,6.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.865,208.332,15.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_152()
    MoveL [[105.656,164.146,6.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.656,164.146,5.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.656,164.146,0.000],[0.00000000,0.97516385,-0.22148467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[112.430,168.403,-5.000],[0.00000000,0.97501653,-0.22213230,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.907,171.217,-5.000],[0.00000000,0.97491892,-0.22256032,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.787,177.367,-5.000],[0.00000000,0.97413334,-0.22597396,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.195,183.098,-5.000],[0.00000000,0.97296875,-0.23093681,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.134,188.412,-5.000],[0.00000000,0.97162411,-0.23653032,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.607,193.310,-5.000],[0.00000000,0.97005610,-0.24288095,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.618,197.793,-5.000],[0.00000000,0.96820689,-0.25015079,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.174,201.863,-5.000],[0.00000000,0.96599769,-0.25855068,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.283,205.523,-5.000],[0.00000000,0.96331882,-0.26835955,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.955,208.774,-5.000],[0.00000000,0.96097023,-0.27665180,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.737,211.031,-5.000],[0.00000000,0.96062589,-0.27784511,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.972,214.446,0.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.972,214.446,5.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.972,214.446,6.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.972,214.446,15.000],[0.00000000,0.96010212,-0.27964964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_153()
    MoveL [[171.925,151.974,6.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.925,151.974,5.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.925,151.974,0.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[164.593,148.772,-5.000],[0.00000000,0.95481335,-0.29720609,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.747,146.656,-5.000],[0.00000000,0.95408299,-0.29954239,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.336,142.820,-5.000],[0.00000000,0.94875259,-0.31601982,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.232,139.218,-5.000],[0.00000000,0.94191403,-0.33585407,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.428,135.839,-5.000],[0.00000000,0.93554731,-0.35320141,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.917,132.671,-5.000],[0.00000000,0.92964507,-0.36845630,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.692,129.709,-5.000],[0.00000000,0.92418543,-0.38194409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.747,126.946,-5.000],[0.00000000,0.91913930,-0.39393266,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.077,124.377,-5.000],[0.00000000,0.91447482,-0.40464282,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.679,122.001,-5.000],[0.00000000,0.91015991,-0.41425709,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.547,119.814,-5.000],[0.00000000,0.90709906,-0.42091722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.307,119.106,-5.000],[0.00000000,0.90670906,-0.42175666,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.379,118.035,0.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.379,118.035,5.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.379,118.035,6.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.379,118.035,15.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_154()
    MoveL [[173.172,162.694,6.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.172,162.694,5.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.172,162.694,0.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.841,159.492,-5.000],[0.00000000,0.95513114,-0.29618323,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.016,155.202,-5.000],[0.00000000,0.95408044,-0.29955053,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.016,151.534,-5.000],[0.00000000,0.94874799,-0.31603363,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.280,148.063,-5.000],[0.00000000,0.94191057,-0.33586377,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.804,144.787,-5.000],[0.00000000,0.93554472,-0.35320827,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.586,141.700,-5.000],[0.00000000,0.92964313,-0.36846119,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.624,138.801,-5.000],[0.00000000,0.92418397,-0.38194762,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.916,136.089,-5.000],[0.00000000,0.91913820,-0.39393523,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.460,133.561,-5.000],[0.00000000,0.91447398,-0.40464471,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.255,131.216,-5.000],[0.00000000,0.91015927,-0.41425850,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.299,129.055,-5.000],[0.00000000,0.90709878,-0.42091782,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.675,127.620,-5.000],[0.00000000,0.90653746,-0.42212537,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.747,126.549,0.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.747,126.549,5.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.747,126.549,6.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.747,126.549,15.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_155()
    MoveL [[169.441,171.239,6.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.441,171.239,5.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.441,171.239,0.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[162.109,168.038,-5.000],[0.00000000,0.95512996,-0.29618705,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.284,163.748,-5.000],[0.00000000,0.95407763,-0.29955946,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.697,160.248,-5.000],[0.00000000,0.94874298,-0.31604867,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.328,156.909,-5.000],[0.00000000,0.94190686,-0.33587418,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.179,153.734,-5.000],[0.00000000,0.93554197,-0.35321554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.255,150.729,-5.000],[0.00000000,0.92964109,-0.36846633,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.556,147.894,-5.000],[0.00000000,0.92418245,-0.38195129,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.084,145.232,-5.000],[0.00000000,0.91913706,-0.39393789,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.842,142.744,-5.000],[0.00000000,0.91447312,-0.40464666,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.831,140.432,-5.000],[0.00000000,0.91015861,-0.41425994,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.051,138.295,-5.000],[0.00000000,0.90709849,-0.42091844,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.426,136.860,-5.000],[0.00000000,0.90653734,-0.42212564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.498,135.790,0.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.498,135.790,5.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.498,135.790,6.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.498,135.790,15.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_156()
    MoveL [[160.730,177.611,6.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.730,177.611,5.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.730,177.611,0.000],[0.00000000,0.95590744,-0.29366813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.399,174.410,-5.000],[0.00000000,0.95480831,-0.29722229,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.553,172.294,-5.000],[0.00000000,0.95407455,-0.29956928,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.377,168.962,-5.000],[0.00000000,0.94873751,-0.31606510,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.375,165.754,-5.000],[0.00000000,0.94190287,-0.33588537,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.555,162.682,-5.000],[0.00000000,0.93553906,-0.35322326,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.924,159.758,-5.000],[0.00000000,0.92963895,-0.36847173,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.488,156.987,-5.000],[0.00000000,0.92418087,-0.38195513,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.253,154.375,-5.000],[0.00000000,0.91913588,-0.39394065,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.225,151.928,-5.000],[0.00000000,0.91447223,-0.40464867,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.407,149.647,-5.000],[0.00000000,0.91015794,-0.41426143,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.803,147.536,-5.000],[0.00000000,0.90709820,-0.42091907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.562,146.829,-5.000],[0.00000000,0.90670854,-0.42175778,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.634,145.758,0.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.634,145.758,5.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.634,145.758,6.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.634,145.758,15.000],[0.00000000,0.90611756,-0.42302597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_157()
    MoveL [[172.736,100.788,6.000],[0.00000000,0.98055398,0.19624957,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.736,100.788,5.000],[0.00000000,0.98055398,0.19624957,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.736,100.788,0.000],[0.00000000,0.98055398,0.19624957,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[171.399,92.901,-5.000],[0.00000000,0.98095418,0.19423930,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.516,87.687,-5.000],[0.00000000,0.98121644,0.19291009,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.250,75.345,-5.000],[0.00000000,0.98322800,0.18238067,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.737,63.599,-5.000],[0.00000000,0.98591811,0.16722880,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.971,52.445,-5.000],[0.00000000,0.98861993,0.15043483,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.946,41.878,-5.000],[0.00000000,0.99128050,0.13176865,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.654,31.895,-5.000],[0.00000000,0.99382373,0.11097024,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.086,22.491,-5.000],[0.00000000,0.99614245,0.08775092,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.229,13.663,-5.000],[0.00000000,0.99786057,0.06537798,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.189,9.464,-5.000],[0.00000000,0.99884629,0.04802166,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.925,7.046,-5.000],[0.00000000,0.99923350,0.03914594,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.070,5.410,-3.846],[0.00000000,0.99945086,0.03313575,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.281,2.225,-1.563],[0.00000000,0.99967517,0.02548620,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[142.872,1.498,-1.042],[0.00000000,0.99995352,0.00964113,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[142.419,0.799,-0.521],[0.00000000,0.99998074,-0.00620637,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[141.965,0.100,0.000],[0.00000000,0.99998074,-0.00620637,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[141.965,0.100,5.000],[0.00000000,0.99998074,-0.00620637,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.965,0.100,6.000],[0.00000000,0.99998074,-0.00620637,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.965,0.100,15.000],[0.00000000,0.99998074,-0.00620637,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_158()
    MoveL [[164.451,107.703,6.000],[0.00000000,0.98055398,0.19624957,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.451,107.703,5.000],[0.00000000,0.98055398,0.19624957,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.451,107.703,0.000],[0.00000000,0.98055398,0.19624957,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[163.114,99.816,-5.000],[0.00000000,0.98083832,0.19482351,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.322,89.246,-5.000],[0.00000000,0.98121611,0.19291177,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.103,77.159,-5.000],[0.00000000,0.98322728,0.18238454,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.650,65.693,-5.000],[0.00000000,0.98591725,0.16723388,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.960,54.847,-5.000],[0.00000000,0.98861891,0.15044153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.032,44.617,-5.000],[0.00000000,0.99127932,0.13177750,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.863,35.004,-5.000],[0.00000000,0.99382243,0.11098191,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.449,26.006,-5.000],[0.00000000,0.99614110,0.08776624,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.787,17.622,-5.000],[0.00000000,0.99785983,0.06538931,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.861,13.660,-5.000],[0.00000000,0.99884602,0.04802729,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.871,9.851,-5.000],[0.00000000,0.99945065,0.03314211,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.213,6.901,-5.000],[0.00000000,0.99979088,0.02045007,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[134.817,6.196,-4.494],[0.00000000,0.99984834,0.01741523,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[132.697,2.694,-1.936],[0.00000000,0.99999965,0.00083813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.004,0.100,0.000],[0.00000000,0.99997066,-0.00766019,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.004,0.100,5.000],[0.00000000,0.99997066,-0.00766019,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.004,0.100,6.000],[0.00000000,0.99997066,-0.00766019,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.004,0.100,15.000],[0.00000000,0.99997066,-0.00766019,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_159()
    MoveL [[155.257,109.262,6.000],[0.00000000,0.98055398,0.19624957,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.257,109.262,5.000],[0.00000000,0.98055398,0.19624957,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.257,109.262,0.000],[0.00000000,0.98055398,0.19624957,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.920,101.374,-5.000],[0.00000000,0.98083817,0.19482425,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.128,90.804,-5.000],[0.00000000,0.98121576,0.19291352,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.957,78.973,-5.000],[0.00000000,0.98322653,0.18238859,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.564,67.788,-5.000],[0.00000000,0.98591634,0.16723925,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.950,57.248,-5.000],[0.00000000,0.98861782,0.15044866,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.118,47.356,-5.000],[0.00000000,0.99127806,0.13178700,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.071,38.114,-5.000],[0.00000000,0.99382101,0.11099460,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.812,29.522,-5.000],[0.00000000,0.99613961,0.08778316,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.344,21.581,-5.000],[0.00000000,0.99785900,0.06540195,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.533,17.855,-5.000],[0.00000000,0.99884572,0.04803366,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.672,14.293,-5.000],[0.00000000,0.99945041,0.03314938,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.762,10.893,-5.000],[0.00000000,0.99984820,0.01742349,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.803,7.656,-5.000],[0.00000000,0.99999333,0.00365227,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[124.288,6.848,-5.000],[0.00000000,0.99999537,0.00304339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[119.991,0.100,0.000],[0.00000000,0.99999792,-0.00204073,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[119.991,0.100,5.000],[0.00000000,0.99999792,-0.00204073,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.991,0.100,6.000],[0.00000000,0.99999792,-0.00204073,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.991,0.100,15.000],[0.00000000,0.99999792,-0.00204073,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_160()
    MoveL [[145.155,105.464,6.000],[0.00000000,0.93396496,-0.35736460,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.155,105.464,5.000],[0.00000000,0.93396496,-0.35736460,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.155,105.464,0.000],[0.00000000,0.93396496,-0.35736460,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.818,97.576,-5.000],[0.00000000,0.93323166,-0.35927521,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.934,92.363,-5.000],[0.00000000,0.93274481,-0.36053727,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.810,80.788,-5.000],[0.00000000,0.92882897,-0.37050876,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.477,69.882,-5.000],[0.00000000,0.92301899,-0.38475440,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.940,59.650,-5.000],[0.00000000,0.91634319,-0.40039375,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.205,50.095,-5.000],[0.00000000,0.90863428,-0.41759279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.280,41.223,-5.000],[0.00000000,0.89968954,-0.43653034,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.175,33.037,-5.000],[0.00000000,0.88926477,-0.45739280,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.901,25.540,-5.000],[0.00000000,0.87877199,-0.47724185,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.205,22.051,-5.000],[0.00000000,0.87033368,-0.49246246,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.473,18.734,-5.000],[0.00000000,0.86290189,-0.50537147,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.706,15.590,-5.000],[0.00000000,0.85484606,-0.51888169,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.908,12.618,-5.000],[0.00000000,0.84840380,-0.52934959,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.094,8.141,-5.000],[0.00000000,0.84751510,-0.53077128,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.837,1.368,0.000],[0.00000000,0.84616607,-0.53291930,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[109.837,1.368,5.000],[0.00000000,0.84616607,-0.53291930,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[109.837,1.368,6.000],[0.00000000,0.84616607,-0.53291930,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[109.837,1.368,15.000],[0.00000000,0.84616607,-0.53291930,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_161()
    MoveL [[66.948,0.100,6.000],[0.00000000,0.83098225,-0.55629894,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[66.948,0.100,5.000],[0.00000000,0.83098225,-0.55629894,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[66.948,0.100,0.000],[0.00000000,0.83098225,-0.55629894,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[63.720,3.514,-2.937],[0.00000000,0.83098225,-0.55629894,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.763,5.584,-4.717],[0.00000000,0.82018432,-0.57209937,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[61.478,5.936,-5.000],[0.00000000,0.81744524,-0.57600632,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[59.970,7.797,-5.000],[0.00000000,0.80261938,-0.59649152,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.177,10.010,-5.000],[0.00000000,0.80121971,-0.59837026,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.399,14.356,-5.000],[0.00000000,0.79811626,-0.60250348,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.430,18.619,-5.000],[0.00000000,0.79449151,-0.60727526,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.270,22.798,-5.000],[0.00000000,0.79026425,-0.61276619,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.921,26.891,-5.000],[0.00000000,0.78534092,-0.61906351,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.382,30.896,-5.000],[0.00000000,0.77961053,-0.62626465,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.656,34.812,-5.000],[0.00000000,0.77293725,-0.63448247,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.744,38.637,-5.000],[0.00000000,0.76514905,-0.64385319,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.646,42.371,-5.000],[0.00000000,0.75601959,-0.65454898,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.364,46.012,-5.000],[0.00000000,0.74749437,-0.66426814,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.268,48.593,-5.000],[0.00000000,0.73491389,-0.67816043,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.171,51.173,-5.000],[0.00000000,0.72096723,-0.69296916,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.183,52.426,-5.000],[0.00000000,0.72278594,-0.69107198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[6.252,53.012,-4.313],[0.00000000,0.72350809,-0.69031590,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[3.176,54.574,-2.156],[0.00000000,0.73924122,-0.67344073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,56.136,0.000],[0.00000000,0.73924122,-0.67344073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,56.136,5.000],[0.00000000,0.73924122,-0.67344073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,56.136,6.000],[0.00000000,0.73924122,-0.67344073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,56.136,15.000],[0.00000000,0.73924122,-0.67344073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_162()
    MoveL [[59.483,0.100,6.000],[0.00000000,0.83610943,-0.54856269,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.483,0.100,5.000],[0.00000000,0.83610943,-0.54856269,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.483,0.100,0.000],[0.00000000,0.83610943,-0.54856269,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[57.754,1.861,-1.542],[0.00000000,0.83062126,-0.55683779,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.070,5.927,-4.971],[0.00000000,0.81739448,-0.57607835,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[54.038,5.959,-5.000],[0.00000000,0.81736946,-0.57611385,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[50.211,9.903,-5.000],[0.00000000,0.81422223,-0.58055332,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.178,13.791,-5.000],[0.00000000,0.81053582,-0.58568906,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.970,17.588,-5.000],[0.00000000,0.80625654,-0.59156606,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.589,21.295,-5.000],[0.00000000,0.80129328,-0.59827175,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.034,24.911,-5.000],[0.00000000,0.79553760,-0.60590422,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.307,28.436,-5.000],[0.00000000,0.78885641,-0.61457755,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.406,31.868,-5.000],[0.00000000,0.78108077,-0.62443001,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.333,35.208,-5.000],[0.00000000,0.77198807,-0.63563702,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.088,38.455,-5.000],[0.00000000,0.76340633,-0.64591856,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.099,41.838,-5.000],[0.00000000,0.74623876,-0.66567838,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.084,44.671,-1.401],[0.00000000,0.72944329,-0.68404129,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,45.712,0.000],[0.00000000,0.73468843,-0.67840468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,45.712,5.000],[0.00000000,0.73468843,-0.67840468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,45.712,6.000],[0.00000000,0.73468843,-0.67840468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,45.712,15.000],[0.00000000,0.73468843,-0.67840468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_163()
    MoveL [[51.845,0.100,6.000],[0.00000000,0.84311420,-0.53773455,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.845,0.100,5.000],[0.00000000,0.84311420,-0.53773455,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.845,0.100,0.000],[0.00000000,0.84311420,-0.53773455,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.963,1.843,-1.603],[0.00000000,0.83794190,-0.54575944,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.023,5.451,-4.942],[0.00000000,0.83091978,-0.55639223,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[45.953,5.511,-5.000],[0.00000000,0.83085886,-0.55648320,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[41.925,8.962,-5.000],[0.00000000,0.82720656,-0.56189795,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.670,12.378,-5.000],[0.00000000,0.82290547,-0.56817831,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.258,15.699,-5.000],[0.00000000,0.81792837,-0.57532007,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.686,18.926,-5.000],[0.00000000,0.81216992,-0.58342097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.957,22.059,-5.000],[0.00000000,0.80550032,-0.59259533,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.068,25.098,-5.000],[0.00000000,0.79775441,-0.60298250,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.020,28.045,-5.000],[0.00000000,0.78871404,-0.61476024,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.812,30.899,-5.000],[0.00000000,0.77936310,-0.62657255,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[7.244,31.689,-5.000],[0.00000000,0.77449753,-0.63257693,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[3.672,33.490,-2.500],[0.00000000,0.76270303,-0.64674887,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,35.291,0.000],[0.00000000,0.74973253,-0.66174098,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,35.291,5.000],[0.00000000,0.74973253,-0.66174098,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,35.291,6.000],[0.00000000,0.74973253,-0.66174098,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,35.291,15.000],[0.00000000,0.74973253,-0.66174098,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_164()
    MoveL [[43.074,0.100,6.000],[0.00000000,0.86069950,-0.50911331,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.074,0.100,5.000],[0.00000000,0.86069950,-0.50911331,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.074,0.100,0.000],[0.00000000,0.86069950,-0.50911331,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[41.835,0.998,-0.956],[0.00000000,0.85473485,-0.51906486,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[37.673,4.133,-4.213],[0.00000000,0.84436218,-0.53577281,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[36.644,4.859,-5.000],[0.00000000,0.84337320,-0.53732824,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[33.371,7.168,-5.000],[0.00000000,0.84007860,-0.54246469,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.926,10.103,-5.000],[0.00000000,0.83512275,-0.55006362,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.339,12.941,-5.000],[0.00000000,0.82939281,-0.55866589,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.607,15.682,-5.000],[0.00000000,0.82276285,-0.56838481,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.730,18.329,-5.000],[0.00000000,0.81507208,-0.57935957,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.707,20.882,-5.000],[0.00000000,0.80610751,-0.59176911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.383,21.988,-5.000],[0.00000000,0.80183242,-0.59754897,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.536,23.342,-3.030],[0.00000000,0.79619734,-0.60503702,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,25.296,0.000],[0.00000000,0.78390138,-0.62088536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,25.296,5.000],[0.00000000,0.78390138,-0.62088536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,25.296,6.000],[0.00000000,0.78390138,-0.62088536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,25.296,15.000],[0.00000000,0.78390138,-0.62088536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_165()
    MoveL [[2.506,29.016,6.000],[0.00000000,0.90441588,-0.42665198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.506,29.016,5.000],[0.00000000,0.90441588,-0.42665198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.506,29.016,0.000],[0.00000000,0.90441588,-0.42665198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[10.253,27.022,-5.000],[0.00000000,0.90478136,-0.42587637,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[10.988,26.833,-5.000],[0.00000000,0.90481600,-0.42580277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[24.669,23.367,-5.000],[0.00000000,0.90606678,-0.42313472,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.777,20.158,-5.000],[0.00000000,0.90784051,-0.41931565,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.314,17.206,-5.000],[0.00000000,0.90977234,-0.41510755,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.280,14.510,-5.000],[0.00000000,0.91188367,-0.41044875,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.676,12.071,-5.000],[0.00000000,0.91419969,-0.40526402,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.505,9.889,-5.000],[0.00000000,0.91606070,-0.40103963,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[85.250,9.744,-5.000],[0.00000000,0.91611717,-0.40091063,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[93.102,8.214,0.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[93.102,8.214,5.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[93.102,8.214,6.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[93.102,8.214,15.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_166()
    MoveL [[1.814,36.596,6.000],[0.00000000,0.90441588,-0.42665198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.814,36.596,5.000],[0.00000000,0.90441588,-0.42665198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.814,36.596,0.000],[0.00000000,0.90441588,-0.42665198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.561,34.602,-5.000],[0.00000000,0.90469875,-0.42605183,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.775,33.775,-5.000],[0.00000000,0.90481597,-0.42580285,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.402,30.323,-5.000],[0.00000000,0.90606670,-0.42313489,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.452,27.128,-5.000],[0.00000000,0.90784040,-0.41931588,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.924,24.191,-5.000],[0.00000000,0.90977220,-0.41510786,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.818,21.511,-5.000],[0.00000000,0.91188348,-0.41044917,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.135,19.089,-5.000],[0.00000000,0.91419943,-0.40526460,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.875,16.925,-5.000],[0.00000000,0.91606056,-0.40103997,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.132,16.291,-5.000],[0.00000000,0.91625157,-0.40060336,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.985,14.761,0.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[96.985,14.761,5.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.985,14.761,6.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.985,14.761,15.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_167()
    MoveL [[6.079,42.900,6.000],[0.00000000,0.90441588,-0.42665198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.079,42.900,5.000],[0.00000000,0.90441588,-0.42665198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.079,42.900,0.000],[0.00000000,0.90441588,-0.42665198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[13.826,40.906,-5.000],[0.00000000,0.90478130,-0.42587651,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[14.562,40.717,-5.000],[0.00000000,0.90481593,-0.42580292,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[28.135,37.278,-5.000],[0.00000000,0.90606662,-0.42313507,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.126,34.098,-5.000],[0.00000000,0.90784029,-0.41931611,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.534,31.176,-5.000],[0.00000000,0.90977206,-0.41510817,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.357,28.512,-5.000],[0.00000000,0.91188329,-0.41044959,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.595,26.107,-5.000],[0.00000000,0.91419918,-0.40526518,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.245,23.961,-5.000],[0.00000000,0.91606041,-0.40104031,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[87.990,23.816,-5.000],[0.00000000,0.91611690,-0.40091124,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[95.843,22.287,0.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[95.843,22.287,5.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.843,22.287,6.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.843,22.287,15.000],[0.00000000,0.91671124,-0.39955038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_168()
    MoveL [[129.267,0.100,6.000],[0.00000000,0.51920874,-0.85464746,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.267,0.100,5.000],[0.00000000,0.51920874,-0.85464746,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.267,0.100,0.000],[0.00000000,0.51920874,-0.85464746,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.245,6.982,-4.982],[0.00000000,0.52187163,-0.85302403,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[125.230,7.007,-5.000],[0.00000000,0.52189259,-0.85301121,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[117.806,19.355,-5.000],[0.00000000,0.53214087,-0.84665583,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.713,31.783,-5.000],[0.00000000,0.54679603,-0.83726585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.968,44.268,-5.000],[0.00000000,0.56044000,-0.82819503,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.574,56.813,-5.000],[0.00000000,0.57314197,-0.81945609,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.532,69.421,-5.000],[0.00000000,0.58496974,-0.81105512,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.842,82.092,-5.000],[0.00000000,0.59598859,-0.80299290,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.505,94.831,-5.000],[0.00000000,0.60381683,-0.79712310,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.940,98.736,-5.000],[0.00000000,0.60482015,-0.79636209,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.546,104.644,0.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[50.546,104.644,5.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.546,104.644,6.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.546,104.644,15.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_169()
    MoveL [[118.506,0.100,6.000],[0.00000000,0.52472745,-0.85127029,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.506,0.100,5.000],[0.00000000,0.52472745,-0.85127029,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.506,0.100,0.000],[0.00000000,0.52472745,-0.85127029,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[117.165,2.327,-1.625],[0.00000000,0.52462983,-0.85133045,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.382,6.955,-5.000],[0.00000000,0.52751395,-0.84954637,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.903,14.405,-5.000],[0.00000000,0.53214344,-0.84665421,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.987,26.561,-5.000],[0.00000000,0.54679825,-0.83726440,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.418,38.796,-5.000],[0.00000000,0.56044190,-0.82819374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.196,51.111,-5.000],[0.00000000,0.57314360,-0.81945495,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.322,63.507,-5.000],[0.00000000,0.58497112,-0.81105412,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.796,75.984,-5.000],[0.00000000,0.59598976,-0.80299203,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.618,88.544,-5.000],[0.00000000,0.60381737,-0.79712269,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.390,96.461,-5.000],[0.00000000,0.60526060,-0.79602739,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.996,102.369,0.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.996,102.369,5.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.996,102.369,6.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.996,102.369,15.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_170()
    MoveL [[107.686,0.100,6.000],[0.00000000,0.52653743,-0.85015195,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[107.686,0.100,5.000],[0.00000000,0.52653743,-0.85015195,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[107.686,0.100,0.000],[0.00000000,0.52653743,-0.85015195,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[103.531,6.937,-5.000],[0.00000000,0.53136706,-0.84714169,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.000,9.455,-5.000],[0.00000000,0.53314209,-0.84602572,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.261,21.340,-5.000],[0.00000000,0.54680056,-0.83726289,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.867,33.324,-5.000],[0.00000000,0.56044388,-0.82819240,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.818,45.409,-5.000],[0.00000000,0.57314528,-0.81945377,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.112,57.594,-5.000],[0.00000000,0.58497255,-0.81105309,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.750,69.876,-5.000],[0.00000000,0.59599097,-0.80299113,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.732,82.256,-5.000],[0.00000000,0.60381792,-0.79712227,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.503,90.174,-5.000],[0.00000000,0.60526083,-0.79602721,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.110,96.082,0.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.110,96.082,5.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.110,96.082,6.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.110,96.082,15.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_171()
    MoveL [[96.807,0.100,6.000],[0.00000000,0.52877308,-0.84876323,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.807,0.100,5.000],[0.00000000,0.52877308,-0.84876323,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.807,0.100,0.000],[0.00000000,0.52877308,-0.84876323,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[94.098,4.506,-3.232],[0.00000000,0.53425625,-0.84532258,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.554,6.875,-5.000],[0.00000000,0.53682654,-0.84369264,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.536,16.118,-5.000],[0.00000000,0.54680298,-0.83726131,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.317,27.853,-5.000],[0.00000000,0.56044594,-0.82819101,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.439,39.708,-5.000],[0.00000000,0.57314703,-0.81945255,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.902,51.680,-5.000],[0.00000000,0.58497403,-0.81105202,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.704,63.768,-5.000],[0.00000000,0.59599222,-0.80299021,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.845,75.969,-5.000],[0.00000000,0.60381849,-0.79712184,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.280,79.875,-5.000],[0.00000000,0.60482115,-0.79636134,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.886,85.783,0.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.886,85.783,5.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.886,85.783,6.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.886,85.783,15.000],[0.00000000,0.60633625,-0.79520837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_172()
    MoveL [[9.680,32.486,6.000],[0.00000000,0.13833029,-0.99038615,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.680,32.486,5.000],[0.00000000,0.13833029,-0.99038615,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.680,32.486,0.000],[0.00000000,0.13833029,-0.99038615,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[11.932,40.163,-5.000],[0.00000000,0.13508244,-0.99083436,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.421,45.237,-5.000],[0.00000000,0.13293486,-0.99112478,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.596,58.396,-5.000],[0.00000000,0.11669924,-0.99316730,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.337,71.347,-5.000],[0.00000000,0.09498652,-0.99547856,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.644,84.093,-5.000],[0.00000000,0.07327034,-0.99731212,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.519,96.636,-5.000],[0.00000000,0.05164317,-0.99866560,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.965,108.980,-5.000],[0.00000000,0.03019490,-0.99954403,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.983,121.127,-5.000],[0.00000000,0.00901076,-0.99995940,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.576,133.078,-5.000],[0.00000000,0.01183045,0.99993002,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.747,144.836,-5.000],[0.00000000,0.02723451,0.99962907,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.852,149.117,-5.000],[0.00000000,0.02925581,0.99957196,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.550,155.592,0.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[70.550,155.592,5.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.550,155.592,6.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.550,155.592,15.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_173()
    MoveL [[0.100,32.616,6.000],[0.00000000,0.14132542,-0.98996319,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,32.616,5.000],[0.00000000,0.14132542,-0.98996319,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,32.616,0.000],[0.00000000,0.14132542,-0.98996319,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.306,40.306,-5.000],[0.00000000,0.13785014,-0.99045310,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.474,47.862,-5.000],[0.00000000,0.13443355,-0.99092261,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.772,61.409,-5.000],[0.00000000,0.11669908,-0.99316732,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.652,74.743,-5.000],[0.00000000,0.09498668,-0.99547854,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.116,87.864,-5.000],[0.00000000,0.07327080,-0.99731208,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.162,100.773,-5.000],[0.00000000,0.05164391,-0.99866556,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.793,113.472,-5.000],[0.00000000,0.03019590,-0.99954400,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.009,125.961,-5.000],[0.00000000,0.00901198,-0.99995939,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.811,138.241,-5.000],[0.00000000,0.01182905,0.99993003,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.199,150.312,-5.000],[0.00000000,0.02723378,0.99962909,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.494,158.990,-5.000],[0.00000000,0.03014292,0.99954560,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.192,165.465,0.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[66.192,165.465,5.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[66.192,165.465,6.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[66.192,165.465,15.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_174()
    MoveL [[0.100,64.567,6.000],[0.00000000,0.10908682,-0.99403223,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,64.567,5.000],[0.00000000,0.10908682,-0.99403223,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,64.567,0.000],[0.00000000,0.10908682,-0.99403223,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.801,72.097,-5.000],[0.00000000,0.10216462,-0.99476751,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.968,78.139,-5.000],[0.00000000,0.09660763,-0.99532254,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.587,91.635,-5.000],[0.00000000,0.07327123,-0.99731205,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.806,104.911,-5.000],[0.00000000,0.05164462,-0.99866553,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.622,117.964,-5.000],[0.00000000,0.03019685,-0.99954397,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.035,130.796,-5.000],[0.00000000,0.00901314,-0.99995938,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.046,143.404,-5.000],[0.00000000,0.01182772,0.99993005,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.651,155.788,-5.000],[0.00000000,0.02723307,0.99962911,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.947,164.466,-5.000],[0.00000000,0.03014262,0.99954561,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.644,170.941,0.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.644,170.941,5.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.644,170.941,6.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.644,170.941,15.000],[0.00000000,0.03231357,0.99947778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_175()
    MoveL [[0.100,90.461,6.000],[0.00000000,0.89153013,-0.45296141,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,90.461,5.000],[0.00000000,0.89153013,-0.45296141,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,90.461,0.000],[0.00000000,0.89153013,-0.45296141,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.079,92.934,-1.662],[0.00000000,0.89153013,-0.45296141,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.059,95.406,-3.324],[0.00000000,0.88453532,-0.46647322,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.187,97.814,-4.986],[0.00000000,0.87733575,-0.47987705,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[3.196,97.834,-5.000],[0.00000000,0.87732657,-0.47989383,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[8.449,109.048,-5.000],[0.00000000,0.87210522,-0.48931838,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.450,122.457,-5.000],[0.00000000,0.86140144,-0.50792476,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.062,135.630,-5.000],[0.00000000,0.85044700,-0.52606074,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.280,148.566,-5.000],[0.00000000,0.83929942,-0.54366946,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.103,161.264,-5.000],[0.00000000,0.83082269,-0.55653721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.208,165.544,-5.000],[0.00000000,0.82969515,-0.55821677,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.906,172.019,0.000],[0.00000000,0.82798285,-0.56075342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[47.906,172.019,5.000],[0.00000000,0.82798285,-0.56075342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.906,172.019,6.000],[0.00000000,0.82798285,-0.56075342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.906,172.019,15.000],[0.00000000,0.82798285,-0.56075342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_176()
    MoveL [[81.883,164.381,6.000],[0.00000000,0.88331909,-0.46877221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.883,164.381,5.000],[0.00000000,0.88331909,-0.46877221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.883,164.381,0.000],[0.00000000,0.88331909,-0.46877221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[73.887,164.124,-5.000],[0.00000000,0.88346198,-0.46850286,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.602,163.955,-5.000],[0.00000000,0.88355638,-0.46832480,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.348,163.504,-5.000],[0.00000000,0.88430498,-0.46690973,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.762,163.020,-5.000],[0.00000000,0.88538268,-0.46486289,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.844,162.504,-5.000],[0.00000000,0.88658106,-0.46257327,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.593,161.954,-5.000],[0.00000000,0.88792146,-0.45999508,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.005,161.372,-5.000],[0.00000000,0.88950981,-0.45691607,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[8.084,161.315,-5.000],[0.00000000,0.88960073,-0.45673903,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[0.100,160.814,0.000],[0.00000000,0.89038739,-0.45520358,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,160.814,5.000],[0.00000000,0.89038739,-0.45520358,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,160.814,6.000],[0.00000000,0.89038739,-0.45520358,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,160.814,15.000],[0.00000000,0.89038739,-0.45520358,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_177()
    MoveL [[87.612,155.234,6.000],[0.00000000,0.88331909,-0.46877221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.612,155.234,5.000],[0.00000000,0.88331909,-0.46877221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.612,155.234,0.000],[0.00000000,0.88331909,-0.46877221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[79.616,154.978,-5.000],[0.00000000,0.88342051,-0.46858105,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.901,154.635,-5.000],[0.00000000,0.88355636,-0.46832484,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.685,154.185,-5.000],[0.00000000,0.88430494,-0.46690981,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.143,153.703,-5.000],[0.00000000,0.88538262,-0.46486300,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.273,153.189,-5.000],[0.00000000,0.88658097,-0.46257343,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.075,152.642,-5.000],[0.00000000,0.88792134,-0.45999531,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.549,152.063,-5.000],[0.00000000,0.88950509,-0.45692527,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[8.084,151.972,-5.000],[0.00000000,0.88964060,-0.45666136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[0.100,151.471,0.000],[0.00000000,0.89037811,-0.45522174,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,151.471,5.000],[0.00000000,0.89037811,-0.45522174,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,151.471,6.000],[0.00000000,0.89037811,-0.45522174,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,151.471,15.000],[0.00000000,0.89037811,-0.45522174,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_178()
    MoveL [[87.911,145.914,6.000],[0.00000000,0.88331909,-0.46877221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.911,145.914,5.000],[0.00000000,0.88331909,-0.46877221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.911,145.914,0.000],[0.00000000,0.88331909,-0.46877221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[79.915,145.658,-5.000],[0.00000000,0.88342050,-0.46858106,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.199,145.315,-5.000],[0.00000000,0.88355634,-0.46832487,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.022,144.866,-5.000],[0.00000000,0.88430490,-0.46690990,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.523,144.386,-5.000],[0.00000000,0.88538256,-0.46486312,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.701,143.874,-5.000],[0.00000000,0.88658089,-0.46257359,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.557,143.330,-5.000],[0.00000000,0.88792123,-0.45999554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.092,142.754,-5.000],[0.00000000,0.88943023,-0.45707096,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.084,142.630,-5.000],[0.00000000,0.89042613,-0.45512779,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.307,142.148,-0.130],[0.00000000,0.89424330,-0.44758118,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.127,0.000],[0.00000000,0.89818687,-0.43961387,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.127,5.000],[0.00000000,0.89818687,-0.43961387,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.127,6.000],[0.00000000,0.89818687,-0.43961387,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.127,15.000],[0.00000000,0.89818687,-0.43961387,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_179()
    MoveL [[82.779,136.420,6.000],[0.00000000,0.49681051,-0.86785904,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.779,136.420,5.000],[0.00000000,0.49681051,-0.86785904,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.779,136.420,0.000],[0.00000000,0.49681051,-0.86785904,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[74.783,136.164,-5.000],[0.00000000,0.49707503,-0.86770756,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.498,135.995,-5.000],[0.00000000,0.49724986,-0.86760739,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.360,135.547,-5.000],[0.00000000,0.49863802,-0.86681032,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.903,135.069,-5.000],[0.00000000,0.50064172,-0.86565459,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.129,134.559,-5.000],[0.00000000,0.50287700,-0.86435799,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.039,134.017,-5.000],[0.00000000,0.50538633,-0.86289319,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.636,133.445,-5.000],[0.00000000,0.50822321,-0.86122539,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.084,133.287,-5.000],[0.00000000,0.50929015,-0.86059488,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.920,132.843,-0.514],[0.00000000,0.51228180,-0.85881742,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[0.100,132.782,0.000],[0.00000000,0.51482897,-0.85729291,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,132.782,5.000],[0.00000000,0.51482897,-0.85729291,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,132.782,6.000],[0.00000000,0.51482897,-0.85729291,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,132.782,15.000],[0.00000000,0.51482897,-0.85729291,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_180()
    MoveL [[0.816,170.289,6.000],[0.00000000,0.70144055,-0.71272797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.816,170.289,5.000],[0.00000000,0.70144055,-0.71272797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.816,170.289,0.000],[0.00000000,0.70144055,-0.71272797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[5.423,163.749,-5.000],[0.00000000,0.70112599,-0.71303740,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[5.860,163.128,-5.000],[0.00000000,0.70109615,-0.71306675,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.267,132.617,-5.000],[0.00000000,0.70004783,-0.71409595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.267,102.432,-5.000],[0.00000000,0.69898368,-0.71513762,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[48.700,101.808,-5.000],[0.00000000,0.69895250,-0.71516810,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.255,95.232,0.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[53.255,95.232,5.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.255,95.232,6.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.255,95.232,15.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_181()
    MoveL [[0.100,159.000,6.000],[0.00000000,0.69996593,-0.71417624,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,159.000,5.000],[0.00000000,0.69996593,-0.71417624,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,159.000,0.000],[0.00000000,0.69996593,-0.71417624,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.680,152.441,-5.000],[0.00000000,0.69989899,-0.71424183,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.391,128.511,-5.000],[0.00000000,0.69965474,-0.71448110,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.375,98.350,-5.000],[0.00000000,0.69898368,-0.71513762,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.265,95.622,-5.000],[0.00000000,0.69887818,-0.71524072,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.820,89.046,0.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[48.820,89.046,5.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.820,89.046,6.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.820,89.046,15.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_182()
    MoveL [[0.100,146.519,6.000],[0.00000000,0.69966752,-0.71446859,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,146.519,5.000],[0.00000000,0.69966752,-0.71446859,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,146.519,0.000],[0.00000000,0.69966752,-0.71446859,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.675,139.956,-5.000],[0.00000000,0.69961943,-0.71451567,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.515,124.406,-5.000],[0.00000000,0.69950548,-0.71462723,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.483,94.268,-5.000],[0.00000000,0.69898368,-0.71513762,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[36.915,93.644,-5.000],[0.00000000,0.69895250,-0.71516809,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.470,87.068,0.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[41.470,87.068,5.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[41.470,87.068,6.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[41.470,87.068,15.000],[0.00000000,0.69862377,-0.71548922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_183()
    MoveL [[25.246,98.965,6.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.246,98.965,5.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.246,98.965,0.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.293,106.908,-5.000],[0.00000000,0.33375617,-0.94265944,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.662,112.158,-5.000],[0.00000000,0.33317565,-0.94286478,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.876,119.068,-5.000],[0.00000000,0.32921665,-0.94425441,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.092,126.681,-5.000],[0.00000000,0.32465403,-0.94583284,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.308,135.005,-5.000],[0.00000000,0.32086416,-0.94712523,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.522,144.046,-5.000],[0.00000000,0.31766613,-0.94820263,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.735,153.806,-5.000],[0.00000000,0.31493143,-0.94911443,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.946,164.290,-5.000],[0.00000000,0.31256621,-0.94989597,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.155,175.498,-5.000],[0.00000000,0.31050037,-0.95057326,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.361,187.432,-5.000],[0.00000000,0.30868046,-0.95116580,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.564,200.095,-5.000],[0.00000000,0.30743484,-0.95156914,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.241,205.373,-5.000],[0.00000000,0.30727913,-0.95161943,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.751,213.358,0.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.751,213.358,5.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.751,213.358,6.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.751,213.358,15.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_184()
    MoveL [[35.152,94.682,6.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.152,94.682,5.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.152,94.682,0.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[34.198,102.625,-5.000],[0.00000000,0.33401052,-0.94256935,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.921,113.269,-5.000],[0.00000000,0.33317449,-0.94286519,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.147,120.070,-5.000],[0.00000000,0.32921484,-0.94425504,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.372,127.594,-5.000],[0.00000000,0.32465303,-0.94583318,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.595,135.845,-5.000],[0.00000000,0.32086357,-0.94712543,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.815,144.823,-5.000],[0.00000000,0.31766577,-0.94820275,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.032,154.530,-5.000],[0.00000000,0.31493120,-0.94911450,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.246,164.967,-5.000],[0.00000000,0.31256606,-0.94989602,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.458,176.135,-5.000],[0.00000000,0.31050026,-0.95057329,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.666,188.034,-5.000],[0.00000000,0.30868039,-0.95116582,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.871,200.665,-5.000],[0.00000000,0.30743481,-0.95156915,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.216,211.366,-5.000],[0.00000000,0.30721075,-0.95164150,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.726,219.351,0.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.726,219.351,5.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.726,219.351,6.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.726,219.351,15.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_185()
    MoveL [[44.410,95.793,6.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.410,95.793,5.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.410,95.793,0.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.457,103.736,-5.000],[0.00000000,0.33401001,-0.94256953,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.179,114.381,-5.000],[0.00000000,0.33317329,-0.94286561,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.418,121.072,-5.000],[0.00000000,0.32921298,-0.94425569,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.652,128.508,-5.000],[0.00000000,0.32465200,-0.94583354,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.881,136.684,-5.000],[0.00000000,0.32086296,-0.94712563,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.107,145.600,-5.000],[0.00000000,0.31766540,-0.94820287,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.329,155.254,-5.000],[0.00000000,0.31493097,-0.94911458,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.546,165.645,-5.000],[0.00000000,0.31256591,-0.94989607,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.761,176.773,-5.000],[0.00000000,0.31050016,-0.95057333,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.971,188.636,-5.000],[0.00000000,0.30868032,-0.95116584,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.179,201.235,-5.000],[0.00000000,0.30743478,-0.95156916,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.523,211.936,-5.000],[0.00000000,0.30721074,-0.95164151,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.034,219.921,0.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[34.034,219.921,5.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.034,219.921,6.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.034,219.921,15.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_186()
    MoveL [[53.021,102.299,6.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.021,102.299,5.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.021,102.299,0.000],[0.00000000,0.33463420,-0.94234811,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[52.068,110.242,-5.000],[0.00000000,0.33375400,-0.94266021,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.438,115.492,-5.000],[0.00000000,0.33317204,-0.94286605,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.689,122.075,-5.000],[0.00000000,0.32921107,-0.94425636,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.932,129.421,-5.000],[0.00000000,0.32465095,-0.94583390,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.168,137.524,-5.000],[0.00000000,0.32086235,-0.94712584,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.399,146.377,-5.000],[0.00000000,0.31766503,-0.94820300,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.625,155.978,-5.000],[0.00000000,0.31493073,-0.94911466,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.847,166.323,-5.000],[0.00000000,0.31256576,-0.94989613,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.064,177.410,-5.000],[0.00000000,0.31050006,-0.95057336,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.277,189.238,-5.000],[0.00000000,0.30868025,-0.95116587,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.486,201.805,-5.000],[0.00000000,0.30743475,-0.95156916,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.163,207.083,-5.000],[0.00000000,0.30727908,-0.95161944,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.673,215.068,0.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.673,215.068,5.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.673,215.068,6.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.673,215.068,15.000],[0.00000000,0.30704355,-0.95169546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_187()
    MoveL [[102.984,249.900,6.000],[0.00000000,0.34541872,-0.93844867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[102.984,249.900,5.000],[0.00000000,0.34541872,-0.93844867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[102.984,249.900,0.000],[0.00000000,0.34541872,-0.93844867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[103.240,248.119,-1.125],[0.00000000,0.34204594,-0.93968323,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.031,241.969,-5.000],[0.00000000,0.33908520,-0.94075567,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.964,234.723,-5.000],[0.00000000,0.33559209,-0.94200740,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.571,220.809,-5.000],[0.00000000,0.32963339,-0.94410901,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.059,206.378,-5.000],[0.00000000,0.32405395,-0.94603860,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.428,191.431,-5.000],[0.00000000,0.31882031,-0.94781518,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.678,175.969,-5.000],[0.00000000,0.31507566,-0.94906656,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.077,170.696,-5.000],[0.00000000,0.31459428,-0.94922623,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.681,162.719,0.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[111.681,162.719,5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.681,162.719,6.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.681,162.719,15.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_188()
    MoveL [[112.395,249.900,6.000],[0.00000000,0.35371913,-0.93535169,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.395,249.900,5.000],[0.00000000,0.35371913,-0.93535169,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.395,249.900,0.000],[0.00000000,0.35371913,-0.93535169,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[112.480,249.373,-0.334],[0.00000000,0.34620534,-0.93815876,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[113.433,241.968,-5.000],[0.00000000,0.34039863,-0.94028122,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.221,235.852,-5.000],[0.00000000,0.33559257,-0.94200723,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.841,221.821,-5.000],[0.00000000,0.32963378,-0.94410888,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.340,207.280,-5.000],[0.00000000,0.32405427,-0.94603849,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.718,192.231,-5.000],[0.00000000,0.31882057,-0.94781509,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.976,176.673,-5.000],[0.00000000,0.31507578,-0.94906652,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.785,165.983,-5.000],[0.00000000,0.31438296,-0.94929624,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.389,158.006,0.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.389,158.006,5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.389,158.006,6.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.389,158.006,15.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_189()
    MoveL [[121.801,249.900,6.000],[0.00000000,0.33913084,-0.94073922,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.801,249.900,5.000],[0.00000000,0.33913084,-0.94073922,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.801,249.900,0.000],[0.00000000,0.33913084,-0.94073922,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[122.830,241.966,-5.000],[0.00000000,0.33710057,-0.94146864,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.477,236.981,-5.000],[0.00000000,0.33582385,-0.94192481,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.110,222.833,-5.000],[0.00000000,0.32963417,-0.94410874,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.621,208.183,-5.000],[0.00000000,0.32405459,-0.94603838,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.009,193.031,-5.000],[0.00000000,0.31882084,-0.94781500,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.274,177.377,-5.000],[0.00000000,0.31507590,-0.94906648,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.083,166.687,-5.000],[0.00000000,0.31438301,-0.94929623,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.687,158.709,0.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.687,158.709,5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.687,158.709,6.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.687,158.709,15.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_190()
    MoveL [[131.202,249.900,6.000],[0.00000000,0.33917550,-0.94072312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.202,249.900,5.000],[0.00000000,0.33917550,-0.94072312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.202,249.900,0.000],[0.00000000,0.33917550,-0.94072312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.232,241.967,-5.000],[0.00000000,0.33693589,-0.94152759,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.733,238.110,-5.000],[0.00000000,0.33584641,-0.94191676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.380,223.845,-5.000],[0.00000000,0.32963455,-0.94410861,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.902,209.086,-5.000],[0.00000000,0.32405491,-0.94603828,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.299,193.831,-5.000],[0.00000000,0.31882110,-0.94781491,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.572,178.081,-5.000],[0.00000000,0.31507601,-0.94906644,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.971,172.808,-5.000],[0.00000000,0.31459450,-0.94922616,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.575,164.831,0.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[139.575,164.831,5.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.575,164.831,6.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.575,164.831,15.000],[0.00000000,0.31386587,-0.94946733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_191()
    MoveL [[249.900,98.979,6.000],[0.00000000,0.89216207,-0.45171544,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,98.979,5.000],[0.00000000,0.89216207,-0.45171544,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,98.979,0.000],[0.00000000,0.89216207,-0.45171544,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.920,98.416,-5.000],[0.00000000,0.89277206,-0.45050865,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.761,98.263,-5.000],[0.00000000,0.89293682,-0.45018200,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.242,97.448,-5.000],[0.00000000,0.89466111,-0.44674545,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.372,96.599,-5.000],[0.00000000,0.89667936,-0.44268060,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.155,95.717,-5.000],[0.00000000,0.89895531,-0.43804036,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.594,94.801,-5.000],[0.00000000,0.90154056,-0.43269460,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.694,93.855,-5.000],[0.00000000,0.90450108,-0.42647133,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.461,92.879,-5.000],[0.00000000,0.90696348,-0.42120927,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.227,92.129,-5.000],[0.00000000,0.90731505,-0.42045142,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.308,90.993,0.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.308,90.993,5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.308,90.993,6.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.308,90.993,15.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_192()
    MoveL [[249.900,108.326,6.000],[0.00000000,0.89215242,-0.45173450,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,108.326,5.000],[0.00000000,0.89215242,-0.45173450,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,108.326,0.000],[0.00000000,0.89215242,-0.45173450,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.920,107.763,-5.000],[0.00000000,0.89272755,-0.45059686,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.077,107.563,-5.000],[0.00000000,0.89293211,-0.45019135,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.483,106.742,-5.000],[0.00000000,0.89466134,-0.44674499,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.530,105.886,-5.000],[0.00000000,0.89667970,-0.44267993,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.217,104.994,-5.000],[0.00000000,0.89895580,-0.43803934,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.546,104.067,-5.000],[0.00000000,0.90154132,-0.43269303,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.519,103.105,-5.000],[0.00000000,0.90450227,-0.42646880,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.137,102.110,-5.000],[0.00000000,0.90696421,-0.42120770,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.525,100.588,-5.000],[0.00000000,0.90746953,-0.42011791,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.606,99.452,0.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[166.606,99.452,5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.606,99.452,6.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.606,99.452,15.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_193()
    MoveL [[249.900,117.673,6.000],[0.00000000,0.89827005,-0.43944387,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.673,5.000],[0.00000000,0.89827005,-0.43944387,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.673,0.000],[0.00000000,0.89827005,-0.43944387,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.691,117.652,-0.131],[0.00000000,0.89516082,-0.44574333,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[241.920,117.109,-5.000],[0.00000000,0.89358082,-0.44890235,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.392,116.863,-5.000],[0.00000000,0.89285995,-0.45033444,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.725,116.036,-5.000],[0.00000000,0.89466156,-0.44674454,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.687,115.173,-5.000],[0.00000000,0.89668002,-0.44267927,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.278,114.272,-5.000],[0.00000000,0.89895629,-0.43803835,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.498,113.333,-5.000],[0.00000000,0.90154205,-0.43269149,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.343,112.356,-5.000],[0.00000000,0.90450343,-0.42646635,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.813,111.340,-5.000],[0.00000000,0.90696491,-0.42120618,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.201,109.818,-5.000],[0.00000000,0.90746983,-0.42011726,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.282,108.682,0.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.282,108.682,5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.282,108.682,6.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.282,108.682,15.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_194()
    MoveL [[249.900,127.018,6.000],[0.00000000,0.89302689,-0.45000330,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,127.018,5.000],[0.00000000,0.89302689,-0.45000330,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,127.018,0.000],[0.00000000,0.89302689,-0.45000330,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.073,126.957,-0.518],[0.00000000,0.89251778,-0.45101220,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[241.920,126.457,-5.000],[0.00000000,0.89273332,-0.45058542,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.708,126.162,-5.000],[0.00000000,0.89286011,-0.45033413,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.966,125.330,-5.000],[0.00000000,0.89466179,-0.44674410,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.844,124.459,-5.000],[0.00000000,0.89668034,-0.44267862,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.340,123.549,-5.000],[0.00000000,0.89895676,-0.43803738,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.450,122.599,-5.000],[0.00000000,0.90154277,-0.43269000,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.168,121.606,-5.000],[0.00000000,0.90450454,-0.42646399,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.489,120.571,-5.000],[0.00000000,0.90696559,-0.42120473,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.255,119.820,-5.000],[0.00000000,0.90731632,-0.42044868,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.336,118.684,0.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[169.336,118.684,5.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.336,118.684,6.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.336,118.684,15.000],[0.00000000,0.90784575,-0.41930431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_195()
    MoveL [[188.395,117.782,6.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.395,117.782,5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.395,117.782,0.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.850,111.931,-5.000],[0.00000000,0.60764931,-0.79420546,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.456,108.063,-5.000],[0.00000000,0.60577481,-0.79563615,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.241,99.305,-5.000],[0.00000000,0.59207449,-0.80588324,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.877,89.899,-5.000],[0.00000000,0.57460595,-0.81843020,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.373,79.845,-5.000],[0.00000000,0.55824353,-0.82967714,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.732,69.144,-5.000],[0.00000000,0.54294260,-0.83976981,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.962,57.798,-5.000],[0.00000000,0.52864837,-0.84884091,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.065,45.806,-5.000],[0.00000000,0.51530049,-0.85700957,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.161,38.392,-5.000],[0.00000000,0.51122880,-0.85944465,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[183.325,109.546,-5.000],[0.00000000,0.60846984,-0.79357700,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.635,101.704,-5.000],[0.00000000,0.60577148,-0.79563868,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.131,93.271,-5.000],[0.00000000,0.59206832,-0.80588778,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.516,84.175,-5.000],[0.00000000,0.57460074,-0.81843387,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.790,74.418,-5.000],[0.00000000,0.55823917,-0.82968008,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.956,63.999,-5.000],[0.00000000,0.54293899,-0.83977215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.016,52.919,-5.000],[0.00000000,0.52864539,-0.84884277,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.971,41.177,-5.000],[0.00000000,0.51529803,-0.85701105,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.822,28.774,-5.000],[0.00000000,0.50283441,-0.86438276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.437,17.905,-5.000],[0.00000000,0.49020732,-0.87160587,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.572,15.709,-3.454],[0.00000000,0.48764214,-0.87304361,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,10.695,0.000],[0.00000000,0.47842570,-0.87812803,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,10.695,5.000],[0.00000000,0.47842570,-0.87812803,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,10.695,6.000],[0.00000000,0.47842570,-0.87812803,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,10.695,15.000],[0.00000000,0.47842570,-0.87812803,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_197()
    MoveL [[171.049,109.039,6.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.049,109.039,5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.049,109.039,0.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[176.504,103.188,-5.000],[0.00000000,0.60846831,-0.79357817,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.815,95.346,-5.000],[0.00000000,0.60576790,-0.79564141,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.022,87.237,-5.000],[0.00000000,0.59206167,-0.80589266,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.154,78.452,-5.000],[0.00000000,0.57459517,-0.81843777,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.207,68.991,-5.000],[0.00000000,0.55823455,-0.82968318,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.179,58.853,-5.000],[0.00000000,0.54293518,-0.83977461,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.069,48.039,-5.000],[0.00000000,0.52864226,-0.84884472,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.876,36.548,-5.000],[0.00000000,0.51529547,-0.85701259,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.597,24.381,-5.000],[0.00000000,0.50283231,-0.86438398,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.232,11.538,-5.000],[0.00000000,0.49193597,-0.87063138,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.308,7.288,-5.000],[0.00000000,0.49012375,-0.87165286,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.820,0.100,0.000],[0.00000000,0.48705385,-0.87337194,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[244.820,0.100,5.000],[0.00000000,0.48705385,-0.87337194,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.820,0.100,6.000],[0.00000000,0.48705385,-0.87337194,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.820,0.100,15.000],[0.00000000,0.48705385,-0.87337194,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_198()
    MoveL [[167.933,98.707,6.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.933,98.707,5.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.933,98.707,0.000],[0.00000000,0.61047880,-0.79203260,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.388,92.855,-5.000],[0.00000000,0.60764282,-0.79421043,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.994,88.987,-5.000],[0.00000000,0.60576401,-0.79564437,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.913,81.202,-5.000],[0.00000000,0.59205451,-0.80589792,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.792,72.728,-5.000],[0.00000000,0.57458922,-0.81844195,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.624,63.564,-5.000],[0.00000000,0.55822965,-0.82968648,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.402,53.708,-5.000],[0.00000000,0.54293117,-0.83977720,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.123,43.159,-5.000],[0.00000000,0.52863899,-0.84884676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.781,31.919,-5.000],[0.00000000,0.51529280,-0.85701419,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.372,19.988,-5.000],[0.00000000,0.50283014,-0.86438525,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.892,7.367,-5.000],[0.00000000,0.49236072,-0.87039125,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[230.934,7.281,-5.000],[0.00000000,0.49230800,-0.87042107,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[234.460,0.100,0.000],[0.00000000,0.48790787,-0.87289513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[234.460,0.100,5.000],[0.00000000,0.48790787,-0.87289513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[234.460,0.100,6.000],[0.00000000,0.48790787,-0.87289513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[234.460,0.100,15.000],[0.00000000,0.48790787,-0.87289513,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_199()
    MoveL [[246.868,0.100,6.000],[0.00000000,0.65966751,-0.75155756,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.868,0.100,5.000],[0.00000000,0.65966751,-0.75155756,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.868,0.100,0.000],[0.00000000,0.65966751,-0.75155756,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[245.317,4.279,-2.786],[0.00000000,0.66530275,-0.74657367,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.355,6.647,-4.384],[0.00000000,0.67619206,-0.73672539,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[243.958,7.550,-5.000],[0.00000000,0.68074684,-0.73251877,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[243.386,8.853,-5.000],[0.00000000,0.68727192,-0.72640024,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[242.409,10.895,-5.000],[0.00000000,0.69947130,-0.71466069,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.427,12.772,-5.000],[0.00000000,0.71292607,-0.70123920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[240.603,14.205,-5.000],[0.00000000,0.72538265,-0.68834585,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[240.442,14.484,-4.799],[0.00000000,0.72778016,-0.68581050,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[239.457,16.030,-3.653],[0.00000000,0.73974069,-0.67289205,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[248.741,11.307,-1.960],[0.00000000,0.68728461,-0.72638823,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.678,13.529,-3.499],[0.00000000,0.69948852,-0.71464383,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.593,15.604,-4.963],[0.00000000,0.71294955,-0.70121533,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[246.564,15.655,-5.000],[0.00000000,0.71334556,-0.70081246,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[245.500,17.502,-5.000],[0.00000000,0.72756819,-0.68603537,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[245.482,17.534,-4.977],[0.00000000,0.72781228,-0.68577641,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[244.343,19.320,-3.653],[0.00000000,0.73975908,-0.67287183,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[42.402,5.197,-5.000],[0.00000000,0.77747587,-0.62891276,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.380,11.434,-5.000],[0.00000000,0.77121205,-0.63657834,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.527,21.076,-5.000],[0.00000000,0.75601294,-0.65455667,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.876,31.428,-5.000],[0.00000000,0.74482327,-0.66726179,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[15.371,31.994,-5.000],[0.00000000,0.74450614,-0.66761562,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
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
    MoveL [[45.573,11.966,-5.000],[0.00000000,0.77885272,-0.62720685,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.270,16.676,-5.000],[0.00000000,0.77120942,-0.63658152,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.659,26.082,-5.000],[0.00000000,0.75601045,-0.65455954,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.225,36.200,-5.000],[0.00000000,0.74482206,-0.66726314,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.016,38.676,-5.000],[0.00000000,0.74374874,-0.66845928,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.690,44.646,0.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[13.690,44.646,5.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.690,44.646,6.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.690,44.646,15.000],[0.00000000,0.74115318,-0.67133595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_203()
    MoveL [[71.336,0.419,6.000],[0.00000000,0.80253234,-0.59660861,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.336,0.419,5.000],[0.00000000,0.80253234,-0.59660861,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.336,0.419,0.000],[0.00000000,0.80253234,-0.59660861,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[64.961,5.253,-5.000],[0.00000000,0.79891650,-0.60144196,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[64.357,5.712,-5.000],[0.00000000,0.79857193,-0.60189938,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[54.683,13.459,-5.000],[0.00000000,0.78677712,-0.61723720,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.160,21.917,-5.000],[0.00000000,0.77120665,-0.63658487,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.790,31.087,-5.000],[0.00000000,0.75600784,-0.65456256,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.574,40.972,-5.000],[0.00000000,0.74482080,-0.66726455,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[26.069,41.538,-5.000],[0.00000000,0.74450387,-0.66761814,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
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
    MoveL [[3.719,229.897,-3.519],[0.00000000,0.74269061,-0.66963472,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.333,228.162,-5.000],[0.00000000,0.74812889,-0.66355344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.993,226.377,-5.000],[0.00000000,0.75366856,-0.65725466,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.328,223.027,-5.000],[0.00000000,0.76486709,-0.64418812,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.724,219.846,-5.000],[0.00000000,0.77625522,-0.63041878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.182,216.836,-5.000],[0.00000000,0.78779612,-0.61593609,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.701,213.998,-5.000],[0.00000000,0.79944713,-0.60073645,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.283,211.333,-5.000],[0.00000000,0.81115989,-0.58482445,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.926,208.842,-5.000],[0.00000000,0.82288083,-0.56821399,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.631,206.528,-5.000],[0.00000000,0.83455195,-0.55092925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.397,204.391,-5.000],[0.00000000,0.84321325,-0.53757922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[36.065,204.031,-5.000],[0.00000000,0.84346284,-0.53718753,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[43.105,200.233,0.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.105,200.233,5.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.105,200.233,6.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.105,200.233,15.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_205()
    MoveL [[0.100,245.750,6.000],[0.00000000,0.71052788,-0.70366905,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,245.750,5.000],[0.00000000,0.71052788,-0.70366905,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,245.750,0.000],[0.00000000,0.71052788,-0.70366905,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.967,241.894,-3.003],[0.00000000,0.71862881,-0.69539387,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.990,239.421,-5.000],[0.00000000,0.72760024,-0.68600138,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[5.983,238.208,-5.000],[0.00000000,0.73195607,-0.68135183,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[9.047,234.693,-5.000],[0.00000000,0.74268796,-0.66963766,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.159,231.347,-5.000],[0.00000000,0.75366580,-0.65725784,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.320,228.171,-5.000],[0.00000000,0.76486424,-0.64419150,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.529,225.165,-5.000],[0.00000000,0.77625232,-0.63042235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.786,222.329,-5.000],[0.00000000,0.78779323,-0.61593979,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.092,219.663,-5.000],[0.00000000,0.79944430,-0.60074022,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.447,217.168,-5.000],[0.00000000,0.81115718,-0.58482820,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.849,214.842,-5.000],[0.00000000,0.82287832,-0.56821763,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.301,212.686,-5.000],[0.00000000,0.83454969,-0.55093268,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.800,210.700,-5.000],[0.00000000,0.84321219,-0.53758088,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.720,209.125,-5.000],[0.00000000,0.84405624,-0.53625466,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.761,205.326,0.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[48.761,205.326,5.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.761,205.326,6.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.761,205.326,15.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_206()
    MoveL [[5.774,249.900,6.000],[0.00000000,0.72098760,-0.69294797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.774,249.900,5.000],[0.00000000,0.72098760,-0.69294797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.774,249.900,0.000],[0.00000000,0.72098760,-0.69294797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.583,246.349,-2.830],[0.00000000,0.72381520,-0.68999388,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.782,243.662,-5.000],[0.00000000,0.73004328,-0.68340091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[11.460,242.832,-5.000],[0.00000000,0.73195331,-0.68135479,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[14.374,239.488,-5.000],[0.00000000,0.74268503,-0.66964090,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.325,236.316,-5.000],[0.00000000,0.75366272,-0.65726136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.312,233.315,-5.000],[0.00000000,0.76486105,-0.64419529,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.334,230.484,-5.000],[0.00000000,0.77624906,-0.63042637,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.391,227.823,-5.000],[0.00000000,0.78778995,-0.61594398,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.483,225.329,-5.000],[0.00000000,0.79944107,-0.60074452,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.610,223.003,-5.000],[0.00000000,0.81115407,-0.58483251,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.772,220.841,-5.000],[0.00000000,0.82287541,-0.56822184,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.970,218.844,-5.000],[0.00000000,0.83454706,-0.55093666,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.203,217.009,-5.000],[0.00000000,0.84321097,-0.53758280,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[42.871,216.648,-5.000],[0.00000000,0.84346076,-0.53719079,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[49.912,212.850,0.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.912,212.850,5.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.912,212.850,6.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.912,212.850,15.000],[0.00000000,0.84608256,-0.53305188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_207()
    MoveL [[138.381,122.166,6.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.381,122.166,5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.381,122.166,0.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.618,117.156,-5.000],[0.00000000,0.66528203,-0.74659214,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.741,113.845,-5.000],[0.00000000,0.66495140,-0.74688663,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.794,105.696,-5.000],[0.00000000,0.66232435,-0.74921722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.261,97.871,-5.000],[0.00000000,0.65852396,-0.75255976,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.139,90.372,-5.000],[0.00000000,0.65427550,-0.75625629,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.428,83.201,-5.000],[0.00000000,0.64949639,-0.76036468,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.124,76.360,-5.000],[0.00000000,0.64408288,-0.76495571,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.226,69.854,-5.000],[0.00000000,0.63790302,-0.77011670,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.730,63.687,-5.000],[0.00000000,0.63078669,-0.77595628,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.633,57.865,-5.000],[0.00000000,0.62251125,-0.78261085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.930,52.397,-5.000],[0.00000000,0.61551575,-0.78812459,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.560,48.553,-5.000],[0.00000000,0.61450925,-0.78890962,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.052,42.736,0.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[227.052,42.736,5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.052,42.736,6.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.052,42.736,15.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_208()
    MoveL [[139.985,132.838,6.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.985,132.838,5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.985,132.838,0.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.222,127.829,-5.000],[0.00000000,0.66542709,-0.74646285,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.580,121.115,-5.000],[0.00000000,0.66495126,-0.74688675,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.700,112.913,-5.000],[0.00000000,0.66232403,-0.74921752,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.239,105.028,-5.000],[0.00000000,0.65852351,-0.75256016,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.197,97.461,-5.000],[0.00000000,0.65427487,-0.75625683,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.574,90.213,-5.000],[0.00000000,0.64949549,-0.76036544,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.370,83.285,-5.000],[0.00000000,0.64408157,-0.76495682,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.582,76.677,-5.000],[0.00000000,0.63790107,-0.77011832,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.210,70.392,-5.000],[0.00000000,0.63078369,-0.77595872,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.253,64.432,-5.000],[0.00000000,0.62250651,-0.78261462,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.710,58.799,-5.000],[0.00000000,0.61551282,-0.78812687,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.070,51.004,-5.000],[0.00000000,0.61406576,-0.78925486,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.562,45.187,0.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[237.562,45.187,5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[237.562,45.187,6.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[237.562,45.187,15.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_209()
    MoveL [[145.824,140.108,6.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.824,140.108,5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.824,140.108,0.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[152.061,135.099,-5.000],[0.00000000,0.66542703,-0.74646290,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.420,128.385,-5.000],[0.00000000,0.66495113,-0.74688687,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.605,120.129,-5.000],[0.00000000,0.66232370,-0.74921780,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.217,112.184,-5.000],[0.00000000,0.65852306,-0.75256055,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.255,104.550,-5.000],[0.00000000,0.65427425,-0.75625737,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.721,97.225,-5.000],[0.00000000,0.64949461,-0.76036619,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.615,90.209,-5.000],[0.00000000,0.64408030,-0.76495789,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.938,83.500,-5.000],[0.00000000,0.63789918,-0.77011989,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.690,77.098,-5.000],[0.00000000,0.63078082,-0.77596105,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.874,70.999,-5.000],[0.00000000,0.62250201,-0.78261820,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.490,65.201,-5.000],[0.00000000,0.61551006,-0.78812903,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.850,57.406,-5.000],[0.00000000,0.61406458,-0.78925578,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.342,51.589,0.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[244.342,51.589,5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.342,51.589,6.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.342,51.589,15.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_210()
    MoveL [[155.899,143.976,6.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.899,143.976,5.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.899,143.976,0.000],[0.00000000,0.66578198,-0.74614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[162.136,138.967,-5.000],[0.00000000,0.66528178,-0.74659236,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.259,135.655,-5.000],[0.00000000,0.66495099,-0.74688699,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.511,127.346,-5.000],[0.00000000,0.66232338,-0.74921808,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.195,119.341,-5.000],[0.00000000,0.65852262,-0.75256093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.314,111.639,-5.000],[0.00000000,0.65427364,-0.75625789,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.868,104.237,-5.000],[0.00000000,0.64949375,-0.76036693,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.860,97.133,-5.000],[0.00000000,0.64407906,-0.76495893,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.293,90.324,-5.000],[0.00000000,0.63789735,-0.77012140,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.170,83.803,-5.000],[0.00000000,0.63077807,-0.77596329,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.494,77.566,-5.000],[0.00000000,0.62249775,-0.78262159,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.270,71.603,-5.000],[0.00000000,0.61550744,-0.78813107,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.901,67.758,-5.000],[0.00000000,0.61450424,-0.78891352,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.393,61.941,0.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[247.393,61.941,5.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.393,61.941,6.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.393,61.941,15.000],[0.00000000,0.61298462,-0.79009484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_211()
    MoveL [[228.245,76.797,6.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.245,76.797,5.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.245,76.797,0.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[229.218,68.857,-5.000],[0.00000000,0.51099068,-0.85958625,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[229.310,68.103,-5.000],[0.00000000,0.51138528,-0.85935156,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[231.177,55.141,-5.000],[0.00000000,0.52458807,-0.85135618,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.637,41.897,-5.000],[0.00000000,0.54123510,-0.84087131,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.687,28.371,-5.000],[0.00000000,0.55302921,-0.83316186,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[236.868,27.634,-5.000],[0.00000000,0.55335789,-0.83294360,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[238.769,19.863,0.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[238.769,19.863,5.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.769,19.863,6.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.769,19.863,15.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_212()
    MoveL [[235.049,80.209,6.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.049,80.209,5.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.049,80.209,0.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[236.022,72.269,-5.000],[0.00000000,0.51005085,-0.86014425,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.425,68.975,-5.000],[0.00000000,0.51138681,-0.85935065,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.250,56.309,-5.000],[0.00000000,0.52459092,-0.85135443,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.658,43.342,-5.000],[0.00000000,0.54123757,-0.84086972,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.650,30.075,-5.000],[0.00000000,0.55303036,-0.83316110,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.439,26.852,-5.000],[0.00000000,0.55414171,-0.83242235,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.340,19.081,0.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[246.340,19.081,5.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.340,19.081,6.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.340,19.081,15.000],[0.00000000,0.55681699,-0.83063520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_213()
    MoveL [[242.475,78.541,6.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[242.475,78.541,5.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[242.475,78.541,0.000],[0.00000000,0.50682496,-0.86204899,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.448,70.600,-5.000],[0.00000000,0.51099354,-0.85958455,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[243.540,69.847,-5.000],[0.00000000,0.51138841,-0.85934969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[245.322,57.477,-5.000],[0.00000000,0.52459390,-0.85135259,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.679,44.788,-5.000],[0.00000000,0.53929089,-0.84211955,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[248.213,42.316,-5.000],[0.00000000,0.54075024,-0.84118320,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,34.496,0.000],[0.00000000,0.54535723,-0.83820373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,34.496,5.000],[0.00000000,0.54535723,-0.83820373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,34.496,6.000],[0.00000000,0.54535723,-0.83820373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,34.496,15.000],[0.00000000,0.54535723,-0.83820373,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_214()
    MoveL [[237.861,21.295,6.000],[0.00000000,0.71710702,-0.69696307,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[237.861,21.295,5.000],[0.00000000,0.71710702,-0.69696307,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[237.861,21.295,0.000],[0.00000000,0.71710702,-0.69696307,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.282,16.050,-3.653],[0.00000000,0.71330350,-0.70085528,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.289,14.137,-5.000],[0.00000000,0.70325152,-0.71094114,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[234.091,13.755,-5.000],[0.00000000,0.70122586,-0.71293919,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[232.859,11.630,-5.000],[0.00000000,0.68604404,-0.72756002,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[232.228,10.631,-5.000],[0.00000000,0.67426318,-0.73849114,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[231.588,9.674,-5.000],[0.00000000,0.66418468,-0.74756853,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[230.939,8.759,-5.000],[0.00000000,0.65353718,-0.75689441,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[230.280,7.886,-5.000],[0.00000000,0.64229465,-0.76645781,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[229.613,7.055,-5.000],[0.00000000,0.63043263,-0.77624397,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[228.938,6.266,-5.000],[0.00000000,0.61792898,-0.78623392,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[228.254,5.518,-5.000],[0.00000000,0.60476472,-0.79640419,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[227.748,5.000,-5.000],[0.00000000,0.59464338,-0.80398958,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[227.563,4.810,-4.835],[0.00000000,0.59092507,-0.80672645,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[226.863,4.144,-4.231],[0.00000000,0.57640039,-0.81716742,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[226.156,3.517,-3.640],[0.00000000,0.56118737,-0.82768879,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[225.440,2.930,-3.062],[0.00000000,0.54529004,-0.83824744,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[224.718,2.382,-2.495],[0.00000000,0.52867080,-0.84882695,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[221.443,0.100,0.000],[0.00000000,0.52014321,-0.85407906,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.443,0.100,5.000],[0.00000000,0.52014321,-0.85407906,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.443,0.100,6.000],[0.00000000,0.52014321,-0.85407906,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.443,0.100,15.000],[0.00000000,0.52014321,-0.85407906,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_215()
    MoveL [[243.147,18.696,6.000],[0.00000000,0.71710702,-0.69696307,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[243.147,18.696,5.000],[0.00000000,0.71710702,-0.69696307,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[243.147,18.696,0.000],[0.00000000,0.71710702,-0.69696307,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[240.568,13.450,-3.653],[0.00000000,0.71329516,-0.70086376,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.575,11.538,-5.000],[0.00000000,0.70416769,-0.71003371,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[239.256,10.923,-5.000],[0.00000000,0.70120686,-0.71295789,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[237.880,8.549,-5.000],[0.00000000,0.68603017,-0.72757310,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[237.168,7.421,-5.000],[0.00000000,0.67425650,-0.73849724,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[236.439,6.331,-5.000],[0.00000000,0.66417725,-0.74757514,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[236.286,6.117,-5.000],[0.00000000,0.66201365,-0.74949178,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[235.693,5.281,-4.359],[0.00000000,0.65352895,-0.75690152,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[234.930,4.269,-3.567],[0.00000000,0.64228560,-0.76646540,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[234.149,3.297,-2.788],[0.00000000,0.63042274,-0.77625200,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[233.351,2.364,-2.021],[0.00000000,0.61791827,-0.78624234,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[232.535,1.471,-1.265],[0.00000000,0.60475325,-0.79641290,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[231.992,0.916,-0.779],[0.00000000,0.59798118,-0.80151014,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[231.847,0.767,-0.649],[0.00000000,0.58565061,-0.81056361,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[231.701,0.619,-0.519],[0.00000000,0.57318300,-0.81942739,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[231.539,0.489,-0.390],[0.00000000,0.56058126,-0.82809942,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[231.377,0.359,-0.260],[0.00000000,0.54784834,-0.83657767,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[231.052,0.100,0.000],[0.00000000,0.54784834,-0.83657767,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[231.052,0.100,5.000],[0.00000000,0.54784834,-0.83657767,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[231.052,0.100,6.000],[0.00000000,0.54784834,-0.83657767,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[231.052,0.100,15.000],[0.00000000,0.54784834,-0.83657767,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_216()
    MoveL [[235.320,0.100,6.000],[0.00000000,0.44443721,-0.89581000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.320,0.100,5.000],[0.00000000,0.44443721,-0.89581000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.320,0.100,0.000],[0.00000000,0.44443721,-0.89581000,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.480,8.098,-5.000],[0.00000000,0.44369318,-0.89617876,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.604,14.314,-5.000],[0.00000000,0.44311477,-0.89646489,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.961,28.094,-5.000],[0.00000000,0.44030176,-0.89784985,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.389,41.216,-5.000],[0.00000000,0.43800840,-0.89897088,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[236.416,41.975,-5.000],[0.00000000,0.43793884,-0.89900477,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[236.705,49.969,0.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[236.705,49.969,5.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.705,49.969,6.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.705,49.969,15.000],[0.00000000,0.43720552,-0.89936163,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_217()
    MoveL [[228.150,0.100,6.000],[0.00000000,0.44443784,-0.89580969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.150,0.100,5.000],[0.00000000,0.44443784,-0.89580969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.150,0.100,0.000],[0.00000000,0.44443784,-0.89580969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.310,8.098,-5.000],[0.00000000,0.44370207,-0.89617436,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.438,14.478,-5.000],[0.00000000,0.44311503,-0.89646476,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.796,28.303,-5.000],[0.00000000,0.44030163,-0.89784992,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.225,41.475,-5.000],[0.00000000,0.43800833,-0.89897091,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.345,44.791,-5.000],[0.00000000,0.43777300,-0.89908554,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[221.141,8.098,-5.000],[0.00000000,0.44375655,-0.89614738,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.271,14.641,-5.000],[0.00000000,0.44314590,-0.89644950,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.631,28.511,-5.000],[0.00000000,0.44030150,-0.89784998,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.061,41.734,-5.000],[0.00000000,0.43800825,-0.89897095,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[222.089,42.492,-5.000],[0.00000000,0.43793871,-0.89900483,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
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
    MoveL [[227.021,37.298,-5.000],[0.00000000,0.56921745,-0.82218702,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[226.283,31.862,-5.000],[0.00000000,0.54958441,-0.83543819,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.732,28.041,-5.000],[0.00000000,0.53348863,-0.84580723,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.181,24.220,-5.000],[0.00000000,0.51704365,-0.85595903,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.646,20.751,-5.000],[0.00000000,0.49980973,-0.86613523,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.111,17.282,-5.000],[0.00000000,0.48216975,-0.87607781,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.592,14.166,-5.000],[0.00000000,0.46351225,-0.88609051,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.073,11.050,-5.000],[0.00000000,0.44437505,-0.89584084,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.509,7.958,-5.000],[0.00000000,0.42137895,-0.90688466,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.066,5.528,-3.456],[0.00000000,0.40279548,-0.91529001,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.611,3.279,-2.022],[0.00000000,0.38398548,-0.92333913,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[231.550,39.900,-4.091],[0.00000000,0.60318608,-0.79760049,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[231.441,38.449,-5.000],[0.00000000,0.59847205,-0.80114368,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[231.180,34.978,-5.000],[0.00000000,0.58705979,-0.80954358,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.919,31.507,-5.000],[0.00000000,0.57545327,-0.81783466,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.618,27.659,-5.000],[0.00000000,0.56092865,-0.82786415,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.318,23.811,-5.000],[0.00000000,0.54607890,-0.83773375,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.033,20.311,-5.000],[0.00000000,0.53074449,-0.84753188,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.748,16.812,-5.000],[0.00000000,0.51503291,-0.85717041,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.479,13.661,-5.000],[0.00000000,0.49872561,-0.86675992,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.210,10.511,-5.000],[0.00000000,0.48197391,-0.87618557,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.988,8.063,-5.000],[0.00000000,0.46652063,-0.88451032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.702,4.907,-3.019],[0.00000000,0.44598051,-0.89504267,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.463,2.503,-1.509],[0.00000000,0.42769753,-0.90392191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.225,0.100,0.000],[0.00000000,0.40877195,-0.91263656,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.225,0.100,5.000],[0.00000000,0.40877195,-0.91263656,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.225,0.100,6.000],[0.00000000,0.40877195,-0.91263656,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.225,0.100,15.000],[0.00000000,0.40877195,-0.91263656,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_221()
    MoveL [[236.058,44.645,6.000],[0.00000000,0.75070773,-0.66063447,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.058,44.645,5.000],[0.00000000,0.75070773,-0.66063447,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.058,44.645,0.000],[0.00000000,0.75070773,-0.66063447,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.871,42.120,-1.583],[0.00000000,0.75070773,-0.66063447,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.684,39.594,-3.166],[0.00000000,0.76028575,-0.64958878,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.645,37.062,-4.749],[0.00000000,0.77601047,-0.63072003,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[235.639,36.660,-5.000],[0.00000000,0.77703534,-0.62945697,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[235.554,31.152,-5.000],[0.00000000,0.79093924,-0.61189470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.504,27.277,-5.000],[0.00000000,0.80157746,-0.59789094,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.455,23.401,-5.000],[0.00000000,0.81207254,-0.58355651,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.420,19.872,-5.000],[0.00000000,0.82250692,-0.56875510,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.386,16.342,-5.000],[0.00000000,0.83280168,-0.55357146,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.366,13.157,-5.000],[0.00000000,0.84305660,-0.53782485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.347,9.971,-5.000],[0.00000000,0.85317219,-0.52162939,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[235.344,8.100,-5.000],[0.00000000,0.85983807,-0.51056683,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[235.340,6.192,-3.808],[0.00000000,0.86656919,-0.49905694,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.337,4.285,-2.616],[0.00000000,0.87323585,-0.48729781,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.346,2.192,-1.308],[0.00000000,0.88146840,-0.47224301,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.354,0.100,0.000],[0.00000000,0.88960886,-0.45672319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.354,0.100,5.000],[0.00000000,0.88960886,-0.45672319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.354,0.100,6.000],[0.00000000,0.88960886,-0.45672319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.354,0.100,15.000],[0.00000000,0.88960886,-0.45672319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_222()
    MoveL [[246.144,0.100,6.000],[0.00000000,0.88793937,-0.45996052,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.144,0.100,5.000],[0.00000000,0.88793937,-0.45996052,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.144,0.100,0.000],[0.00000000,0.88793937,-0.45996052,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[246.262,8.099,-5.000],[0.00000000,0.88807050,-0.45970729,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.591,30.334,-5.000],[0.00000000,0.88843461,-0.45900321,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.918,61.465,-5.000],[0.00000000,0.88916489,-0.45758694,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[246.924,62.224,-5.000],[0.00000000,0.88918533,-0.45754721,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[246.992,70.223,0.000],[0.00000000,0.88940072,-0.45712838,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[246.992,70.223,5.000],[0.00000000,0.88940072,-0.45712838,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.992,70.223,6.000],[0.00000000,0.88940072,-0.45712838,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.992,70.223,15.000],[0.00000000,0.88940072,-0.45712838,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_223()
    MoveL [[238.975,0.100,6.000],[0.00000000,0.88793941,-0.45996044,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.975,0.100,5.000],[0.00000000,0.88793941,-0.45996044,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.975,0.100,0.000],[0.00000000,0.88793941,-0.45996044,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[239.093,8.099,-5.000],[0.00000000,0.88807014,-0.45970798,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.424,30.424,-5.000],[0.00000000,0.88843463,-0.45900317,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.750,61.525,-5.000],[0.00000000,0.88916489,-0.45758693,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.778,64.843,-5.000],[0.00000000,0.88923405,-0.45745251,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.845,72.843,0.000],[0.00000000,0.88940072,-0.45712838,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[239.845,72.843,5.000],[0.00000000,0.88940072,-0.45712838,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.845,72.843,6.000],[0.00000000,0.88940072,-0.45712838,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.845,72.843,15.000],[0.00000000,0.88940072,-0.45712838,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_224()
    MoveL [[231.806,0.100,6.000],[0.00000000,0.41033954,-0.91193281,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[231.806,0.100,5.000],[0.00000000,0.41033954,-0.91193281,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[231.806,0.100,0.000],[0.00000000,0.41033954,-0.91193281,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[231.807,0.111,-0.007],[0.00000000,0.41033954,-0.91193281,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[231.808,0.122,-0.014],[0.00000000,0.42865281,-0.90346930,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[231.808,0.132,-0.020],[0.00000000,0.44679161,-0.89463806,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[231.925,8.099,-5.000],[0.00000000,0.44704158,-0.89451318,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.256,30.514,-5.000],[0.00000000,0.44774470,-0.89416144,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.582,61.585,-5.000],[0.00000000,0.44915804,-0.89345232,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[232.588,62.344,-5.000],[0.00000000,0.44919796,-0.89343225,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[232.656,70.344,0.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[232.656,70.344,5.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.656,70.344,6.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.656,70.344,15.000],[0.00000000,0.44961868,-0.89322060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_225()
    MoveL [[249.900,61.310,6.000],[0.00000000,0.62865525,-0.77768411,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,61.310,5.000],[0.00000000,0.62865525,-0.77768411,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,61.310,0.000],[0.00000000,0.62865525,-0.77768411,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.356,62.533,-0.837],[0.00000000,0.63861986,-0.76952237,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[246.339,68.472,-5.000],[0.00000000,0.64180114,-0.76687110,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.881,75.277,-5.000],[0.00000000,0.64543336,-0.76381659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.895,87.540,-5.000],[0.00000000,0.63901426,-0.76919488,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.399,99.320,-5.000],[0.00000000,0.63381971,-0.77348082,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[231.085,100.010,-5.000],[0.00000000,0.63366196,-0.77361006,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[227.770,107.292,0.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[227.770,107.292,5.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.770,107.292,6.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.770,107.292,15.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_226()
    MoveL [[249.900,45.925,6.000],[0.00000000,0.65178916,-0.75840022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,45.925,5.000],[0.00000000,0.65178916,-0.75840022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,45.925,0.000],[0.00000000,0.65178916,-0.75840022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[246.214,53.025,-5.000],[0.00000000,0.65090740,-0.75915713,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.989,59.238,-5.000],[0.00000000,0.65013513,-0.75981860,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.465,72.080,-5.000],[0.00000000,0.64543278,-0.76381707,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.427,84.451,-5.000],[0.00000000,0.63901351,-0.76919551,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.875,96.350,-5.000],[0.00000000,0.63381928,-0.77348117,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.500,99.370,-5.000],[0.00000000,0.63328555,-0.77391822,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.186,106.651,0.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[220.186,106.651,5.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[220.186,106.651,6.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[220.186,106.651,15.000],[0.00000000,0.63199755,-0.77497038,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_227()
    MoveL [[247.814,34.820,6.000],[0.00000000,0.97484153,-0.22289906,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.814,34.820,5.000],[0.00000000,0.97484153,-0.22289906,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.814,34.820,0.000],[0.00000000,0.97484153,-0.22289906,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[244.039,41.873,-5.000],[0.00000000,0.97449172,-0.22442344,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[243.680,42.542,-5.000],[0.00000000,0.97445841,-0.22456803,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[236.623,55.944,-5.000],[0.00000000,0.97323935,-0.22979377,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.049,68.884,-5.000],[0.00000000,0.97145358,-0.23722972,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.959,81.362,-5.000],[0.00000000,0.96943276,-0.24535714,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.351,93.380,-5.000],[0.00000000,0.96775866,-0.25187930,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[218.036,94.071,-5.000],[0.00000000,0.96770729,-0.25207657,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[214.722,101.352,0.000],[0.00000000,0.96716345,-0.25415517,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.722,101.352,5.000],[0.00000000,0.96716345,-0.25415517,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.722,101.352,6.000],[0.00000000,0.96716345,-0.25415517,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.722,101.352,15.000],[0.00000000,0.96716345,-0.25415517,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_228()
    MoveL [[198.221,113.768,6.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.221,113.768,5.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.221,113.768,0.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.163,114.726,-5.000],[0.00000000,0.96698312,-0.25484043,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.917,114.817,-5.000],[0.00000000,0.96691397,-0.25510268,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[211.163,115.275,-5.000],[0.00000000,0.96480660,-0.26296049,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.019,115.701,-5.000],[0.00000000,0.96245220,-0.27145122,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.496,116.098,-5.000],[0.00000000,0.96058526,-0.27798553,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.605,116.467,-5.000],[0.00000000,0.95906981,-0.28316972,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.350,116.809,-5.000],[0.00000000,0.95781576,-0.28738296,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.735,117.124,-5.000],[0.00000000,0.95676119,-0.29087459,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[241.905,117.131,-5.000],[0.00000000,0.95678349,-0.29080121,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[249.762,117.414,-0.086],[0.00000000,0.95780689,-0.28741254,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.422,0.000],[0.00000000,0.95931079,-0.28235228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.422,5.000],[0.00000000,0.95931079,-0.28235228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.422,6.000],[0.00000000,0.95931079,-0.28235228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,117.422,15.000],[0.00000000,0.95931079,-0.28235228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_229()
    MoveL [[196.538,106.345,6.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.538,106.345,5.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.538,106.345,0.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.481,107.303,-5.000],[0.00000000,0.96714605,-0.25422139,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.775,107.700,-5.000],[0.00000000,0.96691169,-0.25511131,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.856,108.140,-5.000],[0.00000000,0.96480327,-0.26297274,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.587,108.555,-5.000],[0.00000000,0.96245070,-0.27145655,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.969,108.945,-5.000],[0.00000000,0.96058452,-0.27798809,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.001,109.309,-5.000],[0.00000000,0.95906942,-0.28317105,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.684,109.648,-5.000],[0.00000000,0.95781554,-0.28738370,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.905,109.957,-5.000],[0.00000000,0.95680988,-0.29071438,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[242.017,109.962,-4.930],[0.00000000,0.95679431,-0.29076563,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[249.900,110.250,0.000],[0.00000000,0.95634305,-0.29224643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,110.250,5.000],[0.00000000,0.95634305,-0.29224643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,110.250,6.000],[0.00000000,0.95634305,-0.29224643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,110.250,15.000],[0.00000000,0.95634305,-0.29224643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_230()
    MoveL [[199.938,99.534,6.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.938,99.534,5.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.938,99.534,0.000],[0.00000000,0.96770770,-0.25207501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.880,100.492,-5.000],[0.00000000,0.96697879,-0.25485685,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[208.633,100.583,-5.000],[0.00000000,0.96690922,-0.25512067,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[212.548,101.006,-5.000],[0.00000000,0.96479968,-0.26298590,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.156,101.410,-5.000],[0.00000000,0.96244912,-0.27146213,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.441,101.792,-5.000],[0.00000000,0.96058375,-0.27799074,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.397,102.152,-5.000],[0.00000000,0.95906902,-0.28317242,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.017,102.488,-5.000],[0.00000000,0.95781532,-0.28738445,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.905,102.782,-5.000],[0.00000000,0.95685070,-0.29058002,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[242.298,102.799,-4.754],[0.00000000,0.95679541,-0.29076202,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[249.900,103.077,0.000],[0.00000000,0.95634542,-0.29223866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,103.077,5.000],[0.00000000,0.95634542,-0.29223866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,103.077,6.000],[0.00000000,0.95634542,-0.29223866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,103.077,15.000],[0.00000000,0.95634542,-0.29223866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_231()
    MoveL [[249.900,100.477,6.000],[0.00000000,0.88501105,-0.46557002,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,100.477,5.000],[0.00000000,0.88501105,-0.46557002,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,100.477,0.000],[0.00000000,0.88501105,-0.46557002,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.906,100.163,-5.000],[0.00000000,0.88562775,-0.46439583,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.889,100.084,-5.000],[0.00000000,0.88578311,-0.46409943,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.005,99.630,-5.000],[0.00000000,0.88748834,-0.46083018,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.849,99.135,-5.000],[0.00000000,0.88950155,-0.45693215,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.427,98.600,-5.000],[0.00000000,0.89184118,-0.45234866,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.743,98.025,-5.000],[0.00000000,0.89459253,-0.44688276,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.807,97.414,-5.000],[0.00000000,0.89787285,-0.44025487,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.629,96.768,-5.000],[0.00000000,0.90184725,-0.43205502,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.228,96.093,-5.000],[0.00000000,0.90530932,-0.42475291,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.990,95.373,-5.000],[0.00000000,0.90582084,-0.42366095,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.064,94.285,0.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.064,94.285,5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.064,94.285,6.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.064,94.285,15.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_232()
    MoveL [[249.900,109.809,6.000],[0.00000000,0.88500778,-0.46557624,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,109.809,5.000],[0.00000000,0.88500778,-0.46557624,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,109.809,0.000],[0.00000000,0.88500778,-0.46557624,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.906,109.495,-5.000],[0.00000000,0.88560250,-0.46444399,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.495,109.400,-5.000],[0.00000000,0.88578159,-0.46410233,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.540,108.943,-5.000],[0.00000000,0.88748862,-0.46082964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.303,108.444,-5.000],[0.00000000,0.88950199,-0.45693129,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.786,107.903,-5.000],[0.00000000,0.89184191,-0.45234722,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.989,107.320,-5.000],[0.00000000,0.89459378,-0.44688025,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.916,106.696,-5.000],[0.00000000,0.89787513,-0.44025022,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.571,106.033,-5.000],[0.00000000,0.90185168,-0.43204576,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.959,105.331,-5.000],[0.00000000,0.90531225,-0.42474667,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.338,103.872,-5.000],[0.00000000,0.90604626,-0.42317865,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.413,102.783,0.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[166.413,102.783,5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.413,102.783,6.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.413,102.783,15.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_233()
    MoveL [[249.900,119.140,6.000],[0.00000000,0.89637121,-0.44330424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,119.140,5.000],[0.00000000,0.89637121,-0.44330424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,119.140,0.000],[0.00000000,0.89637121,-0.44330424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.834,119.134,-0.042],[0.00000000,0.89071677,-0.45455873,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[241.906,118.826,-5.000],[0.00000000,0.88704974,-0.46167387,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.101,118.717,-5.000],[0.00000000,0.88573846,-0.46418464,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.076,118.256,-5.000],[0.00000000,0.88748889,-0.46082910,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.758,117.753,-5.000],[0.00000000,0.88950243,-0.45693044,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.145,117.205,-5.000],[0.00000000,0.89184262,-0.45234582,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.235,116.614,-5.000],[0.00000000,0.89459500,-0.44687783,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.025,115.978,-5.000],[0.00000000,0.89787730,-0.44024579,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.513,115.297,-5.000],[0.00000000,0.90185583,-0.43203711,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.691,114.569,-5.000],[0.00000000,0.90531496,-0.42474089,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.069,113.110,-5.000],[0.00000000,0.90604742,-0.42317618,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.144,112.022,0.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.144,112.022,5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.144,112.022,6.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.144,112.022,15.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_234()
    MoveL [[249.900,128.471,6.000],[0.00000000,0.88625716,-0.46319354,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,128.471,5.000],[0.00000000,0.88625716,-0.46319354,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,128.471,0.000],[0.00000000,0.88625716,-0.46319354,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.501,128.453,-0.250],[0.00000000,0.88559008,-0.46446767,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[241.906,128.158,-5.000],[0.00000000,0.88569462,-0.46426829,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.707,128.034,-5.000],[0.00000000,0.88573864,-0.46418429,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.612,127.570,-5.000],[0.00000000,0.88748917,-0.46082858,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.212,127.062,-5.000],[0.00000000,0.88950286,-0.45692961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.504,126.508,-5.000],[0.00000000,0.89184331,-0.45234446,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.481,125.908,-5.000],[0.00000000,0.89459617,-0.44687548,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.135,125.261,-5.000],[0.00000000,0.89787937,-0.44024156,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.454,124.562,-5.000],[0.00000000,0.90185971,-0.43202900,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.422,123.807,-5.000],[0.00000000,0.90531748,-0.42473551,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.183,123.088,-5.000],[0.00000000,0.90582574,-0.42365047,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.257,121.999,0.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[169.257,121.999,5.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.257,121.999,6.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.257,121.999,15.000],[0.00000000,0.90659222,-0.42200776,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_235()
    MoveL [[0.100,211.794,6.000],[0.00000000,0.63990816,-0.76845140,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,211.794,5.000],[0.00000000,0.63990816,-0.76845140,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,211.794,0.000],[0.00000000,0.63990816,-0.76845140,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.563,204.582,-5.000],[0.00000000,0.63464333,-0.77280517,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.059,201.467,-5.000],[0.00000000,0.63235967,-0.77467493,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.609,190.954,-5.000],[0.00000000,0.61731608,-0.78671523,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.613,185.796,-5.000],[0.00000000,0.60453458,-0.79657889,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.437,180.705,-5.000],[0.00000000,0.59364697,-0.80472559,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.081,175.680,-5.000],[0.00000000,0.58219031,-0.81305255,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.546,170.721,-5.000],[0.00000000,0.57325499,-0.81937703,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[16.750,169.990,-5.000],[0.00000000,0.57299065,-0.81956190,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[18.903,162.285,0.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[18.903,162.285,5.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.903,162.285,6.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.903,162.285,15.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_236()
    MoveL [[0.100,226.825,6.000],[0.00000000,0.65669802,-0.75415364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.825,5.000],[0.00000000,0.65669802,-0.75415364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.825,0.000],[0.00000000,0.65669802,-0.75415364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.877,219.773,-5.000],[0.00000000,0.65241528,-0.75786167,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.148,215.534,-5.000],[0.00000000,0.64983087,-0.76007884,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.567,204.471,-5.000],[0.00000000,0.63387108,-0.77343872,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.257,193.636,-5.000],[0.00000000,0.61731206,-0.78671839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.329,188.304,-5.000],[0.00000000,0.60453267,-0.79658035,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.218,183.029,-5.000],[0.00000000,0.59364486,-0.80472715,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.925,177.811,-5.000],[0.00000000,0.58218798,-0.81305421,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.450,172.650,-5.000],[0.00000000,0.57325377,-0.81937788,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.343,169.454,-5.000],[0.00000000,0.57235952,-0.82000279,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.495,161.749,0.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[26.495,161.749,5.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.495,161.749,6.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.495,161.749,15.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_237()
    MoveL [[1.881,237.986,6.000],[0.00000000,0.66684974,-0.74519221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.881,237.986,5.000],[0.00000000,0.66684974,-0.74519221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.881,237.986,0.000],[0.00000000,0.66684974,-0.74519221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[5.848,231.039,-5.000],[0.00000000,0.66339939,-0.74826550,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[6.225,230.380,-5.000],[0.00000000,0.66307131,-0.74855624,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[12.514,218.828,-5.000],[0.00000000,0.65112860,-0.75896742,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.075,207.476,-5.000],[0.00000000,0.63386582,-0.77344303,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.905,196.318,-5.000],[0.00000000,0.61730827,-0.78672136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.044,190.812,-5.000],[0.00000000,0.60453088,-0.79658171,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.999,185.353,-5.000],[0.00000000,0.59364289,-0.80472860,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.769,179.942,-5.000],[0.00000000,0.58218583,-0.81305575,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.354,174.579,-5.000],[0.00000000,0.57325265,-0.81937867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[30.558,173.848,-5.000],[0.00000000,0.57298851,-0.81956340,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[32.710,166.143,0.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.710,166.143,5.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.710,166.143,6.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.710,166.143,15.000],[0.00000000,0.57020078,-0.82150537,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_238()
    MoveL [[20.074,158.430,6.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.074,158.430,5.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.074,158.430,0.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[22.428,150.785,-5.000],[0.00000000,0.57863580,-0.81558605,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[22.651,150.059,-5.000],[0.00000000,0.57841693,-0.81574129,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[26.794,135.984,-5.000],[0.00000000,0.57105194,-0.82091393,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.724,121.369,-5.000],[0.00000000,0.56162111,-0.82739454,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.440,106.215,-5.000],[0.00000000,0.55270013,-0.83338020,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.945,90.520,-5.000],[0.00000000,0.54425797,-0.83891791,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.238,74.284,-5.000],[0.00000000,0.53817787,-0.84283129,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.382,73.539,-5.000],[0.00000000,0.53800713,-0.84294029,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[42.899,65.684,0.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.899,65.684,5.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.899,65.684,6.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.899,65.684,15.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_239()
    MoveL [[12.470,158.767,6.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.470,158.767,5.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.470,158.767,0.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[14.824,151.121,-5.000],[0.00000000,0.57915695,-0.81521606,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.800,147.950,-5.000],[0.00000000,0.57841645,-0.81574163,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.894,134.042,-5.000],[0.00000000,0.57105105,-0.82091455,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.781,119.586,-5.000],[0.00000000,0.56162036,-0.82739505,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.461,104.581,-5.000],[0.00000000,0.55269950,-0.83338062,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.934,89.027,-5.000],[0.00000000,0.54425743,-0.83891826,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.200,72.925,-5.000],[0.00000000,0.53817763,-0.84283144,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.829,69.667,-5.000],[0.00000000,0.53759992,-0.84320005,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.346,61.812,0.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.346,61.812,5.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.346,61.812,6.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.346,61.812,15.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_240()
    MoveL [[6.372,154.212,6.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.372,154.212,5.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.372,154.212,0.000],[0.00000000,0.58094023,-0.81394622,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.726,146.566,-5.000],[0.00000000,0.57863492,-0.81558668,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.949,145.841,-5.000],[0.00000000,0.57841596,-0.81574198,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[12.994,132.101,-5.000],[0.00000000,0.57105015,-0.82091518,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.838,117.803,-5.000],[0.00000000,0.56161959,-0.82739557,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.481,102.947,-5.000],[0.00000000,0.55269885,-0.83338105,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.923,87.535,-5.000],[0.00000000,0.54425688,-0.83891862,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.162,71.566,-5.000],[0.00000000,0.53817737,-0.84283161,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.306,70.821,-5.000],[0.00000000,0.53800667,-0.84294058,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[28.823,62.966,0.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.823,62.966,5.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.823,62.966,6.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.823,62.966,15.000],[0.00000000,0.53620610,-0.84408709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_241()
    MoveL [[24.260,104.299,6.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.260,104.299,5.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.260,104.299,0.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.051,96.391,-5.000],[0.00000000,0.38670955,-0.92220156,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[22.936,95.641,-5.000],[0.00000000,0.38692116,-0.92211280,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[21.734,87.189,-5.000],[0.00000000,0.39369825,-0.91923973,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.606,78.015,-5.000],[0.00000000,0.40175567,-0.91574690,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.552,68.123,-5.000],[0.00000000,0.40871881,-0.91266036,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.575,57.516,-5.000],[0.00000000,0.41479342,-0.90991561,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.674,46.197,-5.000],[0.00000000,0.41892027,-0.90802302,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.618,45.440,-5.000],[0.00000000,0.41903211,-0.90797141,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.028,37.462,0.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.028,37.462,5.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.028,37.462,6.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.028,37.462,15.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_242()
    MoveL [[17.562,107.913,6.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.562,107.913,5.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.562,107.913,0.000],[0.00000000,0.38447781,-0.92313423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[16.352,100.005,-5.000],[0.00000000,0.38620398,-0.92241340,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.850,96.725,-5.000],[0.00000000,0.38691958,-0.92211346,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.628,88.128,-5.000],[0.00000000,0.39369567,-0.91924084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.484,78.830,-5.000],[0.00000000,0.40175402,-0.91574762,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.419,68.830,-5.000],[0.00000000,0.40871773,-0.91266085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.433,58.128,-5.000],[0.00000000,0.41479269,-0.90991594,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.525,46.725,-5.000],[0.00000000,0.41891997,-0.90802316,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.281,43.416,-5.000],[0.00000000,0.41929845,-0.90784845,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.691,35.437,0.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.691,35.437,5.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.691,35.437,6.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.691,35.437,15.000],[0.00000000,0.42021063,-0.90742659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_243()
    MoveL [[10.089,106.467,6.000],[0.00000000,0.85436944,-0.51966611,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[10.089,106.467,5.000],[0.00000000,0.85436944,-0.51966611,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[10.089,106.467,0.000],[0.00000000,0.85436944,-0.51966611,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.879,98.559,-5.000],[0.00000000,0.85562230,-0.51760069,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.764,97.809,-5.000],[0.00000000,0.85574091,-0.51740458,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[7.521,89.068,-5.000],[0.00000000,0.85952519,-0.51109339,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.362,79.645,-5.000],[0.00000000,0.86398136,-0.50352379,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.286,69.537,-5.000],[0.00000000,0.86779199,-0.49692762,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.291,58.740,-5.000],[0.00000000,0.87108555,-0.49113132,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.376,47.253,-5.000],[0.00000000,0.87330682,-0.48717060,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[3.320,46.496,-5.000],[0.00000000,0.87336685,-0.48706297,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[2.731,38.518,0.000],[0.00000000,0.87399879,-0.48592810,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.731,38.518,5.000],[0.00000000,0.87399879,-0.48592810,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.731,38.518,6.000],[0.00000000,0.87399879,-0.48592810,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.731,38.518,15.000],[0.00000000,0.87399879,-0.48592810,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_244()
    MoveL [[5.223,53.628,6.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.223,53.628,5.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.223,53.628,0.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.223,49.365,-3.653],[0.00000000,0.79850183,-0.60199239,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.731,47.826,-5.000],[0.00000000,0.80380315,-0.59489536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[11.902,46.630,-5.000],[0.00000000,0.80787763,-0.58935027,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[14.759,43.945,-5.000],[0.00000000,0.81967836,-0.57282404,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.796,41.311,-5.000],[0.00000000,0.83063740,-0.55681372,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.012,38.728,-5.000],[0.00000000,0.84079654,-0.54135125,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.407,36.197,-5.000],[0.00000000,0.85020147,-0.52645746,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.983,33.718,-5.000],[0.00000000,0.85889989,-0.51214352,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.739,31.292,-5.000],[0.00000000,0.86694006,-0.49841242,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.676,28.918,-5.000],[0.00000000,0.87436968,-0.48526041,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.793,26.598,-5.000],[0.00000000,0.88123503,-0.47267835,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.091,24.332,-5.000],[0.00000000,0.88904185,-0.45782593,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.286,20.892,-5.000],[0.00000000,0.89470777,-0.44665200,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.230,19.962,-3.653],[0.00000000,0.89621476,-0.44362045,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.564,17.571,0.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.564,17.571,5.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.564,17.571,6.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.564,17.571,15.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_245()
    MoveL [[0.928,49.597,6.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.928,49.597,5.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.928,49.597,0.000],[0.00000000,0.79526389,-0.60626344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.927,45.335,-3.653],[0.00000000,0.79849970,-0.60199520,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.435,43.795,-5.000],[0.00000000,0.80347707,-0.59533570,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[7.781,42.421,-5.000],[0.00000000,0.80787357,-0.58935583,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[10.813,39.572,-5.000],[0.00000000,0.81967465,-0.57282936,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.022,36.788,-5.000],[0.00000000,0.83063404,-0.55681872,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.407,34.069,-5.000],[0.00000000,0.84079356,-0.54135588,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.969,31.414,-5.000],[0.00000000,0.85019884,-0.52646170,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.707,28.822,-5.000],[0.00000000,0.85889759,-0.51214737,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.621,26.294,-5.000],[0.00000000,0.86693807,-0.49841587,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.710,23.829,-5.000],[0.00000000,0.87436797,-0.48526350,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.974,21.426,-5.000],[0.00000000,0.88123356,-0.47268109,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.414,19.085,-5.000],[0.00000000,0.88903900,-0.45783147,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.876,15.517,-5.000],[0.00000000,0.89474842,-0.44657056,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.820,14.588,-3.653],[0.00000000,0.89621265,-0.44362472,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.153,12.196,0.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[56.153,12.196,5.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.153,12.196,6.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.153,12.196,15.000],[0.00000000,0.89890965,-0.43813405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_246()
    MoveL [[28.275,12.513,6.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.275,12.513,5.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.275,12.513,0.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.186,13.698,-5.000],[0.00000000,0.97148826,-0.23708765,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[36.937,13.811,-5.000],[0.00000000,0.97151364,-0.23698365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[51.136,16.010,-5.000],[0.00000000,0.97243168,-0.23318795,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.600,18.242,-5.000],[0.00000000,0.97373198,-0.22769723,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.329,20.509,-5.000],[0.00000000,0.97514765,-0.22155599,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.325,22.810,-5.000],[0.00000000,0.97669237,-0.21464395,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.589,25.147,-5.000],[0.00000000,0.97838114,-0.20680994,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.126,27.521,-5.000],[0.00000000,0.98022993,-0.19786178,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.937,29.933,-5.000],[0.00000000,0.98170257,-0.19042074,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[121.672,30.122,-5.000],[0.00000000,0.98174725,-0.19019028,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[129.419,32.116,0.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[129.419,32.116,5.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.419,32.116,6.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.419,32.116,15.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_247()
    MoveL [[24.682,19.223,6.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.682,19.223,5.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.682,19.223,0.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.593,20.408,-5.000],[0.00000000,0.97142772,-0.23733561,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.875,20.900,-5.000],[0.00000000,0.97151360,-0.23698381,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.003,23.088,-5.000],[0.00000000,0.97243159,-0.23318833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.386,25.307,-5.000],[0.00000000,0.97373186,-0.22769775,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.026,27.558,-5.000],[0.00000000,0.97514749,-0.22155672,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.923,29.840,-5.000],[0.00000000,0.97669214,-0.21464499,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.076,32.154,-5.000],[0.00000000,0.97838081,-0.20681146,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.485,34.499,-5.000],[0.00000000,0.98022947,-0.19786405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.150,36.875,-5.000],[0.00000000,0.98170231,-0.19042211,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.364,37.702,-5.000],[0.00000000,0.98185332,-0.18964193,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.111,39.696,0.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.111,39.696,5.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.111,39.696,6.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.111,39.696,15.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_248()
    MoveL [[26.151,26.691,6.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.151,26.691,5.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.151,26.691,0.000],[0.00000000,0.97122014,-0.23818364,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[34.062,27.877,-5.000],[0.00000000,0.97148819,-0.23708794,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.813,27.989,-5.000],[0.00000000,0.97151356,-0.23698397,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[48.869,30.166,-5.000],[0.00000000,0.97243150,-0.23318871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.173,32.372,-5.000],[0.00000000,0.97373174,-0.22769827,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.724,34.607,-5.000],[0.00000000,0.97514732,-0.22155746,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.521,36.870,-5.000],[0.00000000,0.97669190,-0.21464605,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.562,39.160,-5.000],[0.00000000,0.97838049,-0.20681302,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.843,41.476,-5.000],[0.00000000,0.98022900,-0.19786639,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.363,43.817,-5.000],[0.00000000,0.98170203,-0.19042352,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[118.098,44.006,-5.000],[0.00000000,0.98174676,-0.19019282,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[125.846,46.000,0.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.846,46.000,5.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.846,46.000,6.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.846,46.000,15.000],[0.00000000,0.98221484,-0.18776051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_249()
    MoveL [[121.408,26.468,6.000],[0.00000000,0.97246051,-0.23306771,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.408,26.468,5.000],[0.00000000,0.97246051,-0.23306771,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.408,26.468,0.000],[0.00000000,0.97246051,-0.23306771,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[117.780,33.598,-5.000],[0.00000000,0.97189842,-0.23540063,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[117.436,34.275,-5.000],[0.00000000,0.97184481,-0.23562189,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[114.519,40.161,-5.000],[0.00000000,0.97014332,-0.24253237,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.420,46.705,-5.000],[0.00000000,0.96812788,-0.25045639,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.137,53.914,-5.000],[0.00000000,0.96641080,-0.25700228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.666,61.790,-5.000],[0.00000000,0.96493221,-0.26249920,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.005,70.337,-5.000],[0.00000000,0.96364675,-0.26717962,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.154,79.557,-5.000],[0.00000000,0.96251956,-0.27121228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.111,89.451,-5.000],[0.00000000,0.96152354,-0.27472254,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.876,100.021,-5.000],[0.00000000,0.96063735,-0.27780548,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.448,111.267,-5.000],[0.00000000,0.96002604,-0.27991069,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[84.172,111.974,-5.000],[0.00000000,0.96000935,-0.27996792,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[81.262,119.426,0.000],[0.00000000,0.95983324,-0.28057110,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[81.262,119.426,5.000],[0.00000000,0.95983324,-0.28057110,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.262,119.426,6.000],[0.00000000,0.95983324,-0.28057110,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.262,119.426,15.000],[0.00000000,0.95983324,-0.28057110,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_250()
    MoveL [[128.957,27.437,6.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.957,27.437,5.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.957,27.437,0.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.330,34.567,-5.000],[0.00000000,0.64728101,-0.76225146,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.825,37.525,-5.000],[0.00000000,0.64669301,-0.76275039,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.971,43.283,-5.000],[0.00000000,0.64124705,-0.76733449,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.923,49.723,-5.000],[0.00000000,0.63495326,-0.77255055,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.679,56.843,-5.000],[0.00000000,0.62971145,-0.77682912,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.241,64.645,-5.000],[0.00000000,0.62527977,-0.78040067,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.607,73.129,-5.000],[0.00000000,0.62148481,-0.78342621,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.779,82.293,-5.000],[0.00000000,0.61819914,-0.78602152,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.756,92.139,-5.000],[0.00000000,0.61532706,-0.78827191,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.538,102.666,-5.000],[0.00000000,0.61279536,-0.79024164,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.125,113.875,-5.000],[0.00000000,0.61106162,-0.79158303,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.918,116.966,-5.000],[0.00000000,0.61090196,-0.79170626,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.008,124.418,0.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[87.008,124.418,5.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.008,124.418,6.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.008,124.418,15.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_251()
    MoveL [[134.186,32.969,6.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.186,32.969,5.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.186,32.969,0.000],[0.00000000,0.64869703,-0.76104676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.558,40.099,-5.000],[0.00000000,0.64686469,-0.76260479,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[130.214,40.775,-5.000],[0.00000000,0.64669066,-0.76275238,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[127.424,46.405,-5.000],[0.00000000,0.64124342,-0.76733753,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.425,52.740,-5.000],[0.00000000,0.63495126,-0.77255220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.222,59.773,-5.000],[0.00000000,0.62971029,-0.77683007,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.816,67.500,-5.000],[0.00000000,0.62527906,-0.78040124,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.210,75.920,-5.000],[0.00000000,0.62148436,-0.78342657,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.405,85.030,-5.000],[0.00000000,0.61819885,-0.78602175,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.401,94.827,-5.000],[0.00000000,0.61532686,-0.78827207,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.200,105.312,-5.000],[0.00000000,0.61279522,-0.79024175,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.802,116.483,-5.000],[0.00000000,0.61106156,-0.79158308,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[97.526,117.190,-5.000],[0.00000000,0.61101438,-0.79161949,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[94.616,124.642,0.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[94.616,124.642,5.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.616,124.642,6.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.616,124.642,15.000],[0.00000000,0.61051694,-0.79200320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_252()
    MoveL [[81.432,60.771,6.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.432,60.771,5.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.432,60.771,0.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[88.889,63.669,-5.000],[0.00000000,0.13362189,0.99103239,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[89.596,63.943,-5.000],[0.00000000,0.13404249,0.99097559,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[103.312,68.966,-5.000],[0.00000000,0.14828979,0.98894395,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.521,73.565,-5.000],[0.00000000,0.16664332,0.98601724,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.226,77.740,-5.000],[0.00000000,0.18415237,0.98289771,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.426,81.490,-5.000],[0.00000000,0.20082716,0.97962669,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.123,84.814,-5.000],[0.00000000,0.21286541,0.97708153,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[163.868,84.960,-5.000],[0.00000000,0.21320445,0.97700761,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[171.720,86.492,0.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[171.720,86.492,5.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.720,86.492,6.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.720,86.492,15.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_253()
    MoveL [[76.450,66.526,6.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.450,66.526,5.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.450,66.526,0.000],[0.00000000,0.12918717,0.99162023,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[83.907,69.423,-5.000],[0.00000000,0.13261867,0.99116713,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.000,70.625,-5.000],[0.00000000,0.13404155,0.99097571,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.976,75.743,-5.000],[0.00000000,0.14828796,0.98894422,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.440,80.424,-5.000],[0.00000000,0.16664162,0.98601753,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.390,84.669,-5.000],[0.00000000,0.18415080,0.98289800,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.826,88.478,-5.000],[0.00000000,0.20082573,0.97962698,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.750,91.850,-5.000],[0.00000000,0.21286473,0.97708168,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.007,92.485,-5.000],[0.00000000,0.21401194,0.97683105,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.859,94.017,0.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[172.859,94.017,5.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.859,94.017,6.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.859,94.017,15.000],[0.00000000,0.21677649,0.97622126,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_254()
    MoveL [[76.240,74.134,6.000],[0.00000000,0.47955270,-0.87751308,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.240,74.134,5.000],[0.00000000,0.47955270,-0.87751308,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.240,74.134,0.000],[0.00000000,0.47955270,-0.87751308,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[83.696,77.032,-5.000],[0.00000000,0.47562385,-0.87964877,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[84.404,77.307,-5.000],[0.00000000,0.47525061,-0.87985048,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[98.641,82.520,-5.000],[0.00000000,0.46254098,-0.88659790,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.358,87.283,-5.000],[0.00000000,0.44598381,-0.89504103,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.553,91.598,-5.000],[0.00000000,0.42999557,-0.90283100,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.226,95.465,-5.000],[0.00000000,0.41459237,-0.91000724,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.377,98.886,-5.000],[0.00000000,0.40336276,-0.91504016,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[161.122,99.031,-5.000],[0.00000000,0.40304510,-0.91518012,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[168.974,100.563,0.000],[0.00000000,0.39969392,-0.91664866,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[168.974,100.563,5.000],[0.00000000,0.39969392,-0.91664866,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.974,100.563,6.000],[0.00000000,0.39969392,-0.91664866,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.974,100.563,15.000],[0.00000000,0.39969392,-0.91664866,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_255()
    MoveL [[128.559,77.247,6.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.559,77.247,5.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.559,77.247,0.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.083,83.846,-5.000],[0.00000000,0.17154227,-0.98517676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[133.512,84.472,-5.000],[0.00000000,0.17176194,-0.98513849,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[143.122,98.802,-5.000],[0.00000000,0.17918503,-0.98381539,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.664,113.660,-5.000],[0.00000000,0.18872333,-0.98203030,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.138,129.048,-5.000],[0.00000000,0.19561604,-0.98068056,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[162.530,129.698,-5.000],[0.00000000,0.19581034,-0.98064179,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[166.662,136.548,0.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[166.662,136.548,5.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.662,136.548,6.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[166.662,136.548,15.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_256()
    MoveL [[121.200,79.190,6.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.200,79.190,5.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.200,79.190,0.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.724,85.788,-5.000],[0.00000000,0.17101885,-0.98526776,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.600,88.525,-5.000],[0.00000000,0.17176219,-0.98513844,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.129,102.734,-5.000],[0.00000000,0.17918550,-0.98381531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.595,117.476,-5.000],[0.00000000,0.18872375,-0.98203022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.000,132.750,-5.000],[0.00000000,0.19561623,-0.98068052,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.714,135.591,-5.000],[0.00000000,0.19627354,-0.98054918,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.846,142.442,0.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[161.846,142.442,5.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.846,142.442,6.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.846,142.442,15.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_257()
    MoveL [[116.735,85.354,6.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.735,85.354,5.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.735,85.354,0.000],[0.00000000,0.16922634,-0.98557722,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.259,91.953,-5.000],[0.00000000,0.17154273,-0.98517668,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[121.688,92.578,-5.000],[0.00000000,0.17176245,-0.98513840,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[131.135,106.666,-5.000],[0.00000000,0.17918599,-0.98381522,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.527,121.291,-5.000],[0.00000000,0.18872417,-0.98203014,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.862,136.452,-5.000],[0.00000000,0.19561643,-0.98068048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[150.254,137.102,-5.000],[0.00000000,0.19581070,-0.98064171,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[154.386,143.953,0.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.386,143.953,5.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.386,143.953,6.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.386,143.953,15.000],[0.00000000,0.19785786,-0.98023072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_258()
    MoveL [[185.159,174.225,6.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.159,174.225,5.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.159,174.225,0.000],[0.00000000,0.34710254,-0.93782718,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.999,182.011,-5.000],[0.00000000,0.34500080,-0.93860239,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[187.174,182.749,-5.000],[0.00000000,0.34480131,-0.93867569,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[189.515,192.234,-5.000],[0.00000000,0.33736527,-0.94137382,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.892,201.037,-5.000],[0.00000000,0.32623378,-0.94528912,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.310,209.164,-5.000],[0.00000000,0.31316505,-0.94969871,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.772,216.620,-5.000],[0.00000000,0.29763451,-0.95467989,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.286,223.414,-5.000],[0.00000000,0.27892421,-0.96031312,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.862,229.557,-5.000],[0.00000000,0.25946514,-0.96575247,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.178,232.387,-5.000],[0.00000000,0.24322268,-0.96997048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.517,235.060,-5.000],[0.00000000,0.23235557,-0.97263091,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.867,235.733,-5.000],[0.00000000,0.23202422,-0.97271001,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[208.561,242.829,0.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.561,242.829,5.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.561,242.829,6.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.561,242.829,15.000],[0.00000000,0.22853003,-0.97353686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_259()
    MoveL [[191.546,170.085,6.000],[0.00000000,0.83281510,-0.55355127,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.546,170.085,5.000],[0.00000000,0.83281510,-0.55355127,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.546,170.085,0.000],[0.00000000,0.83281510,-0.55355127,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.387,177.871,-5.000],[0.00000000,0.83185473,-0.55499342,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.150,181.100,-5.000],[0.00000000,0.83145565,-0.55559112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.456,190.443,-5.000],[0.00000000,0.82703586,-0.56214916,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.789,199.084,-5.000],[0.00000000,0.82034612,-0.57186733,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.151,207.022,-5.000],[0.00000000,0.81238257,-0.58312483,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.540,214.258,-5.000],[0.00000000,0.80276745,-0.59629223,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.957,220.791,-5.000],[0.00000000,0.79096929,-0.61185586,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.402,226.622,-5.000],[0.00000000,0.77844411,-0.62771393,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.635,229.274,-5.000],[0.00000000,0.76779644,-0.64069386,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.875,231.750,-5.000],[0.00000000,0.76057663,-0.64924817,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.407,234.693,-5.000],[0.00000000,0.75982632,-0.65012611,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.101,241.789,0.000],[0.00000000,0.75801323,-0.65223917,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[216.101,241.789,5.000],[0.00000000,0.75801323,-0.65223917,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[216.101,241.789,6.000],[0.00000000,0.75801323,-0.65223917,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[216.101,241.789,15.000],[0.00000000,0.75801323,-0.65223917,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_260()
    MoveL [[199.111,170.927,6.000],[0.00000000,0.83281510,-0.55355127,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.111,170.927,5.000],[0.00000000,0.83281510,-0.55355127,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.111,170.927,0.000],[0.00000000,0.83281510,-0.55355127,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.951,178.712,-5.000],[0.00000000,0.83157435,-0.55541346,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[201.126,179.451,-5.000],[0.00000000,0.83145641,-0.55558998,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[203.397,188.653,-5.000],[0.00000000,0.82703782,-0.56214628,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.686,197.131,-5.000],[0.00000000,0.82034925,-0.57186285,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.992,204.880,-5.000],[0.00000000,0.81238774,-0.58311762,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.308,211.895,-5.000],[0.00000000,0.80277634,-0.59628026,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.628,218.168,-5.000],[0.00000000,0.79098529,-0.61183517,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.942,223.687,-5.000],[0.00000000,0.77845879,-0.62769572,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.092,226.160,-5.000],[0.00000000,0.76780657,-0.64068172,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.233,228.440,-5.000],[0.00000000,0.76058259,-0.64924119,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[217.584,229.113,-5.000],[0.00000000,0.76036042,-0.64950137,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.278,236.209,0.000],[0.00000000,0.75801323,-0.65223917,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.278,236.209,5.000],[0.00000000,0.75801323,-0.65223917,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.278,236.209,6.000],[0.00000000,0.75801323,-0.65223917,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.278,236.209,15.000],[0.00000000,0.75801323,-0.65223917,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_261()
    MoveL [[210.998,207.654,6.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.998,207.654,5.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.998,207.654,0.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[215.745,201.214,-5.000],[0.00000000,0.70865533,-0.70555484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[216.195,200.603,-5.000],[0.00000000,0.70861636,-0.70559398,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[223.353,190.842,-5.000],[0.00000000,0.70717643,-0.70703712,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.019,181.642,-5.000],[0.00000000,0.70505150,-0.70915610,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.195,173.004,-5.000],[0.00000000,0.70260569,-0.71157940,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.882,164.925,-5.000],[0.00000000,0.69976062,-0.71437740,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.464,159.742,-5.000],[0.00000000,0.69546778,-0.71855728,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.079,157.404,-3.224],[0.00000000,0.69352348,-0.72043402,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.085,0.000],[0.00000000,0.68879202,-0.72495900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.085,5.000],[0.00000000,0.68879202,-0.72495900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.085,6.000],[0.00000000,0.68879202,-0.72495900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.085,15.000],[0.00000000,0.68879202,-0.72495900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_262()
    MoveL [[203.709,205.460,6.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.709,205.460,5.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.709,205.460,0.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.456,199.021,-5.000],[0.00000000,0.70874823,-0.70546151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.425,196.350,-5.000],[0.00000000,0.70861640,-0.70559393,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.560,186.619,-5.000],[0.00000000,0.70717654,-0.70703701,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.202,177.454,-5.000],[0.00000000,0.70505167,-0.70915594,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.349,168.855,-5.000],[0.00000000,0.70260594,-0.71157915,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.003,160.823,-5.000],[0.00000000,0.69976103,-0.71437700,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.163,153.357,-5.000],[0.00000000,0.69641096,-0.71764321,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.564,146.848,-5.000],[0.00000000,0.69074632,-0.72309717,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[245.828,146.458,-4.706],[0.00000000,0.69040541,-0.72342268,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[249.900,140.125,0.000],[0.00000000,0.68619583,-0.72741685,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,140.125,5.000],[0.00000000,0.68619583,-0.72741685,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,140.125,6.000],[0.00000000,0.68619583,-0.72741685,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,140.125,15.000],[0.00000000,0.68619583,-0.72741685,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_263()
    MoveL [[199.458,199.147,6.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.458,199.147,5.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.458,199.147,0.000],[0.00000000,0.70906597,-0.70514215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.205,192.707,-5.000],[0.00000000,0.70865541,-0.70555475,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.655,192.097,-5.000],[0.00000000,0.70861645,-0.70559389,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[211.768,182.396,-5.000],[0.00000000,0.70717666,-0.70703690,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.385,173.266,-5.000],[0.00000000,0.70505184,-0.70915577,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.504,164.707,-5.000],[0.00000000,0.70260620,-0.71157890,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.124,156.721,-5.000],[0.00000000,0.69976144,-0.71437660,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.246,149.311,-5.000],[0.00000000,0.69641164,-0.71764255,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.867,142.477,-5.000],[0.00000000,0.69240999,-0.72150426,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.986,136.224,-5.000],[0.00000000,0.68895314,-0.72480589,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[244.399,135.587,-5.000],[0.00000000,0.68884317,-0.72491040,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[248.753,128.876,0.000],[0.00000000,0.68768313,-0.72601096,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[248.753,128.876,5.000],[0.00000000,0.68768313,-0.72601096,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[248.753,128.876,6.000],[0.00000000,0.68768313,-0.72601096,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[248.753,128.876,15.000],[0.00000000,0.68768313,-0.72601096,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_264()
    MoveL [[249.900,145.487,6.000],[0.00000000,0.91249640,-0.40908474,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,145.487,5.000],[0.00000000,0.91249640,-0.40908474,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,145.487,0.000],[0.00000000,0.91249640,-0.40908474,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[242.173,147.160,-4.941],[0.00000000,0.91169878,-0.41085926,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[242.081,147.181,-5.000],[0.00000000,0.91167258,-0.41091739,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[231.135,149.640,-5.000],[0.00000000,0.90852718,-0.41782575,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.835,152.202,-5.000],[0.00000000,0.90337010,-0.42886182,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.278,154.844,-5.000],[0.00000000,0.89733840,-0.44134318,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.466,157.563,-5.000],[0.00000000,0.89021228,-0.45554592,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.405,160.354,-5.000],[0.00000000,0.88170005,-0.47181037,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.100,163.210,-5.000],[0.00000000,0.87141028,-0.49055491,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.559,166.122,-5.000],[0.00000000,0.86065401,-0.50919021,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.577,167.595,-5.000],[0.00000000,0.85166882,-0.52408036,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.788,169.076,-5.000],[0.00000000,0.84566178,-0.53371917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[174.124,169.443,-5.000],[0.00000000,0.84547874,-0.53400909,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[167.119,173.308,0.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[167.119,173.308,5.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.119,173.308,6.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[167.119,173.308,15.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_265()
    MoveL [[249.900,138.157,6.000],[0.00000000,0.91258416,-0.40888892,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,138.157,5.000],[0.00000000,0.91258416,-0.40888892,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,138.157,0.000],[0.00000000,0.91258416,-0.40888892,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[242.080,139.846,-5.000],[0.00000000,0.91187090,-0.41047712,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[240.675,140.150,-5.000],[0.00000000,0.91174241,-0.41076243,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[229.486,142.664,-5.000],[0.00000000,0.90852607,-0.41782816,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.018,145.268,-5.000],[0.00000000,0.90336845,-0.42886529,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.269,147.963,-5.000],[0.00000000,0.89733588,-0.44134829,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.240,150.749,-5.000],[0.00000000,0.89020836,-0.45555359,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.932,153.626,-5.000],[0.00000000,0.88169377,-0.47182211,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.343,156.593,-5.000],[0.00000000,0.87139996,-0.49057325,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.474,159.651,-5.000],[0.00000000,0.86064507,-0.50920533,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.309,161.214,-5.000],[0.00000000,0.85166326,-0.52408939,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.325,162.800,-5.000],[0.00000000,0.84565860,-0.53372420,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.420,164.403,-5.000],[0.00000000,0.84503982,-0.53470338,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.415,168.268,0.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[161.415,168.268,5.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.415,168.268,6.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.415,168.268,15.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_266()
    MoveL [[247.742,131.309,6.000],[0.00000000,0.91303637,-0.40787816,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.742,131.309,5.000],[0.00000000,0.91303637,-0.40787816,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.742,131.309,0.000],[0.00000000,0.91303637,-0.40787816,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[239.919,132.981,-5.000],[0.00000000,0.91206197,-0.41005239,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[239.177,133.140,-5.000],[0.00000000,0.91196926,-0.41025855,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[227.838,135.688,-5.000],[0.00000000,0.90852500,-0.41783050,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.200,138.334,-5.000],[0.00000000,0.90336686,-0.42886865,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.261,141.082,-5.000],[0.00000000,0.89733348,-0.44135318,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.015,143.935,-5.000],[0.00000000,0.89020465,-0.45556084,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.458,146.898,-5.000],[0.00000000,0.88168791,-0.47183306,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.585,149.976,-5.000],[0.00000000,0.87139050,-0.49059005,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.389,153.181,-5.000],[0.00000000,0.86063697,-0.50921901,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.042,154.834,-5.000],[0.00000000,0.85165836,-0.52409736,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.862,156.524,-5.000],[0.00000000,0.84565582,-0.53372862,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[167.197,156.890,-5.000],[0.00000000,0.84547329,-0.53401772,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[160.193,160.755,0.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[160.193,160.755,5.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.193,160.755,6.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.193,160.755,15.000],[0.00000000,0.84354333,-0.53706112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_267()
    MoveL [[184.119,170.390,6.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.119,170.390,5.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.119,170.390,0.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[178.453,176.037,-5.000],[0.00000000,0.75802336,-0.65222741,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[177.915,176.572,-5.000],[0.00000000,0.75778548,-0.65250377,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[168.784,185.984,-5.000],[0.00000000,0.74916804,-0.66237999,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.297,195.378,-5.000],[0.00000000,0.73679337,-0.67611799,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.455,204.757,-5.000],[0.00000000,0.72317674,-0.69066301,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.260,214.124,-5.000],[0.00000000,0.70818882,-0.70602308,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.713,223.481,-5.000],[0.00000000,0.69169656,-0.72218825,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.817,232.830,-5.000],[0.00000000,0.67838540,-0.73470623,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[132.429,233.482,-5.000],[0.00000000,0.67798381,-0.73507683,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[128.333,240.355,0.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[128.333,240.355,5.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.333,240.355,6.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.333,240.355,15.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_268()
    MoveL [[190.992,173.661,6.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.992,173.661,5.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.992,173.661,0.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.325,179.308,-5.000],[0.00000000,0.75859060,-0.65156758,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.975,181.650,-5.000],[0.00000000,0.75778646,-0.65250263,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.015,190.885,-5.000],[0.00000000,0.74917023,-0.66237751,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.705,200.082,-5.000],[0.00000000,0.73679606,-0.67611506,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.047,209.242,-5.000],[0.00000000,0.72318003,-0.69065958,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.039,218.365,-5.000],[0.00000000,0.70819279,-0.70601910,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.682,227.451,-5.000],[0.00000000,0.69170130,-0.72218371,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.975,236.500,-5.000],[0.00000000,0.67838799,-0.73470384,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.276,239.351,-5.000],[0.00000000,0.67702770,-0.73595754,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.181,246.223,0.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.181,246.223,5.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.181,246.223,6.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.181,246.223,15.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_269()
    MoveL [[194.239,180.545,6.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.239,180.545,5.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.239,180.545,0.000],[0.00000000,0.76052453,-0.64930920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.573,186.192,-5.000],[0.00000000,0.75802518,-0.65222529,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[188.035,186.728,-5.000],[0.00000000,0.75778747,-0.65250145,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[179.246,195.786,-5.000],[0.00000000,0.74917251,-0.66237493,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.114,204.787,-5.000],[0.00000000,0.73679887,-0.67611199,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.638,213.728,-5.000],[0.00000000,0.72318348,-0.69065596,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.818,222.607,-5.000],[0.00000000,0.70819700,-0.70601488,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.650,231.422,-5.000],[0.00000000,0.69170636,-0.72217887,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.133,240.170,-5.000],[0.00000000,0.67839076,-0.73470128,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[144.744,240.822,-5.000],[0.00000000,0.67798871,-0.73507231,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[140.649,247.694,0.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[140.649,247.694,5.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.649,247.694,6.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.649,247.694,15.000],[0.00000000,0.67373868,-0.73896968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_270()
    MoveL [[80.018,249.900,6.000],[0.00000000,0.75921829,-0.65083607,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.018,249.900,5.000],[0.00000000,0.75921829,-0.65083607,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.018,249.900,0.000],[0.00000000,0.75921829,-0.65083607,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[79.751,249.383,-0.364],[0.00000000,0.76247520,-0.64701744,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[78.190,246.202,-2.578],[0.00000000,0.75772992,-0.65256829,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.498,243.144,-4.762],[0.00000000,0.74126509,-0.67121239,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[76.297,242.821,-5.000],[0.00000000,0.73939701,-0.67326968,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[74.674,240.206,-5.000],[0.00000000,0.72406336,-0.68973347,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.717,237.386,-5.000],[0.00000000,0.70619944,-0.70801296,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.626,234.680,-5.000],[0.00000000,0.68776409,-0.72593426,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.399,232.087,-5.000],[0.00000000,0.66886164,-0.74338692,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.035,229.604,-5.000],[0.00000000,0.64960671,-0.76027043,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.531,227.229,-5.000],[0.00000000,0.63012024,-0.77649758,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.885,224.962,-5.000],[0.00000000,0.61052524,-0.79199680,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.094,222.800,-5.000],[0.00000000,0.59094258,-0.80671362,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.156,220.744,-5.000],[0.00000000,0.57628618,-0.81724797,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[54.524,220.324,-5.000],[0.00000000,0.57586570,-0.81754431,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[47.862,215.894,0.000],[0.00000000,0.57142444,-0.82065468,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[47.862,215.894,5.000],[0.00000000,0.57142444,-0.82065468,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.862,215.894,6.000],[0.00000000,0.57142444,-0.82065468,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.862,215.894,15.000],[0.00000000,0.57142444,-0.82065468,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_271()
    MoveL [[87.825,249.900,6.000],[0.00000000,0.25840639,-0.96603630,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.825,249.900,5.000],[0.00000000,0.25840639,-0.96603630,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.825,249.900,0.000],[0.00000000,0.25840639,-0.96603630,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.261,246.382,-2.407],[0.00000000,0.24925417,-0.96843810,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.546,242.887,-4.839],[0.00000000,0.22810097,-0.97363748,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[84.421,242.662,-5.000],[0.00000000,0.22648254,-0.97401522,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[82.681,239.517,-5.000],[0.00000000,0.20381567,-0.97900928,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.665,236.272,-5.000],[0.00000000,0.17900752,-0.98384771,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.499,233.150,-5.000],[0.00000000,0.15380667,-0.98810096,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.183,230.152,-5.000],[0.00000000,0.12835505,-0.99172828,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.716,227.279,-5.000],[0.00000000,0.10280193,-0.99470185,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.099,224.530,-5.000],[0.00000000,0.07729901,-0.99700796,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.331,221.905,-5.000],[0.00000000,0.05199532,-0.99864733,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.413,219.404,-5.000],[0.00000000,0.02703233,-0.99963456,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.344,217.027,-5.000],[0.00000000,0.00253977,-0.99999677,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.125,214.775,-5.000],[0.00000000,0.01551267,0.99987967,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.362,212.938,-5.000],[0.00000000,0.01725401,0.99985114,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.700,208.508,0.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.700,208.508,5.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.700,208.508,6.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.700,208.508,15.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_272()
    MoveL [[95.558,249.900,6.000],[0.00000000,0.26831630,-0.96333087,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.558,249.900,5.000],[0.00000000,0.26831630,-0.96333087,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.558,249.900,0.000],[0.00000000,0.26831630,-0.96333087,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[94.470,247.312,-1.755],[0.00000000,0.26584638,-0.96401541,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.771,243.381,-4.431],[0.00000000,0.25174259,-0.96779423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[92.370,242.564,-5.000],[0.00000000,0.24668337,-0.96909613,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[90.902,239.573,-5.000],[0.00000000,0.22809575,-0.97363871,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.864,235.891,-5.000],[0.00000000,0.20381144,-0.97901016,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.657,232.337,-5.000],[0.00000000,0.17900449,-0.98384826,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.282,228.914,-5.000],[0.00000000,0.15380502,-0.98810122,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.740,225.625,-5.000],[0.00000000,0.12835486,-0.99172830,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.033,222.471,-5.000],[0.00000000,0.10280323,-0.99470171,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.162,219.456,-5.000],[0.00000000,0.07730174,-0.99700774,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.131,216.581,-5.000],[0.00000000,0.05199935,-0.99864712,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.940,213.847,-5.000],[0.00000000,0.02703746,-0.99963442,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.594,211.255,-5.000],[0.00000000,0.00254576,-0.99999676,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.094,208.806,-5.000],[0.00000000,0.01550949,0.99987972,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[62.462,208.386,-5.000],[0.00000000,0.01602444,0.99987160,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[55.800,203.956,0.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[55.800,203.956,5.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.800,203.956,6.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.800,203.956,15.000],[0.00000000,0.02145195,0.99976988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_273()
    MoveL [[136.345,161.892,6.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.345,161.892,5.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.345,161.892,0.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[140.744,168.574,-5.000],[0.00000000,0.18146462,-0.98339747,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[141.162,169.208,-5.000],[0.00000000,0.18175279,-0.98334425,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[144.854,174.984,-5.000],[0.00000000,0.19179134,-0.98143572,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.365,180.821,-5.000],[0.00000000,0.20528132,-0.97870301,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.694,186.720,-5.000],[0.00000000,0.21890130,-0.97574701,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.840,192.680,-5.000],[0.00000000,0.23262886,-0.97256558,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.803,198.701,-5.000],[0.00000000,0.24644030,-0.96915797,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.583,204.782,-5.000],[0.00000000,0.26031079,-0.96552488,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.180,210.922,-5.000],[0.00000000,0.27421465,-0.96166851,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.592,217.123,-5.000],[0.00000000,0.28464414,-0.95863325,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[165.857,217.834,-5.000],[0.00000000,0.28494551,-0.95854372,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[168.650,225.331,0.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[168.650,225.331,5.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.650,225.331,6.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.650,225.331,15.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_274()
    MoveL [[128.950,163.697,6.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.950,163.697,5.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.950,163.697,0.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.350,170.379,-5.000],[0.00000000,0.18077747,-0.98352402,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.175,173.150,-5.000],[0.00000000,0.18175245,-0.98334432,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.763,178.762,-5.000],[0.00000000,0.19179067,-0.98143586,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.172,184.431,-5.000],[0.00000000,0.20528070,-0.97870314,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.402,190.155,-5.000],[0.00000000,0.21890074,-0.97574713,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.454,195.937,-5.000],[0.00000000,0.23262837,-0.97256570,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.327,201.774,-5.000],[0.00000000,0.24643988,-0.96915808,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.022,207.668,-5.000],[0.00000000,0.26031045,-0.96552497,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.538,213.618,-5.000],[0.00000000,0.27421440,-0.96166858,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.875,219.625,-5.000],[0.00000000,0.28464404,-0.95863328,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.033,222.735,-5.000],[0.00000000,0.28566359,-0.95832996,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.826,230.231,0.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[162.826,230.231,5.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.826,230.231,6.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.826,230.231,15.000],[0.00000000,0.28812027,-0.95759423,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_275()
    MoveL [[124.371,169.777,6.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[124.371,169.777,5.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[124.371,169.777,0.000],[0.00000000,0.17842621,-0.98395330,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[128.771,176.458,-5.000],[0.00000000,0.18146397,-0.98339759,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[129.188,177.092,-5.000],[0.00000000,0.18175208,-0.98334439,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[132.671,182.540,-5.000],[0.00000000,0.19178996,-0.98143599,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.978,188.040,-5.000],[0.00000000,0.20528005,-0.97870328,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.111,193.591,-5.000],[0.00000000,0.21890014,-0.97574727,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.068,199.193,-5.000],[0.00000000,0.23262785,-0.97256583,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.851,204.848,-5.000],[0.00000000,0.24643943,-0.96915819,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.460,210.555,-5.000],[0.00000000,0.26031009,-0.96552507,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.896,216.314,-5.000],[0.00000000,0.27421413,-0.96166866,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.158,222.127,-5.000],[0.00000000,0.28464393,-0.95863332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[152.423,222.838,-5.000],[0.00000000,0.28494531,-0.95854378,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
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
    MoveL [[195.433,245.476,-2.811],[0.00000000,0.38486011,-0.92297492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.774,242.036,-5.000],[0.00000000,0.40023780,-0.91641132,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.097,238.492,-5.000],[0.00000000,0.41556719,-0.90956248,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.419,234.948,-5.000],[0.00000000,0.43043217,-0.90262293,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.643,231.451,-5.000],[0.00000000,0.44334821,-0.89634947,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.867,227.955,-5.000],[0.00000000,0.45590271,-0.89002961,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.091,224.458,-5.000],[0.00000000,0.46813097,-0.88365910,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.315,220.961,-5.000],[0.00000000,0.48006408,-0.87723342,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.940,215.545,-5.000],[0.00000000,0.50038122,-0.86580519,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.566,210.129,-5.000],[0.00000000,0.52007216,-0.85412233,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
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
    MoveL [[188.544,245.929,-2.500],[0.00000000,0.41735134,-0.90874521,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.063,241.958,-5.000],[0.00000000,0.43510515,-0.90037965,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.688,238.864,-5.000],[0.00000000,0.44848124,-0.89379224,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.313,235.770,-5.000],[0.00000000,0.46149538,-0.88714261,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.792,232.276,-5.000],[0.00000000,0.47435192,-0.88033531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.271,228.782,-5.000],[0.00000000,0.48684295,-0.87348952,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.751,225.288,-5.000],[0.00000000,0.49900359,-0.86659992,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.230,221.795,-5.000],[0.00000000,0.51086474,-0.85966110,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.130,215.651,-5.000],[0.00000000,0.53264085,-0.84634137,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.031,209.507,-5.000],[0.00000000,0.55364114,-0.83275536,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[182.775,208.075,-4.091],[0.00000000,0.55843701,-0.82954693,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[181.527,201.650,0.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.527,201.650,5.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.527,201.650,6.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.527,201.650,15.000],[0.00000000,0.55535853,-0.83161103,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_278()
    MoveL [[181.860,249.900,6.000],[0.00000000,0.43526380,-0.90030296,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.860,249.900,5.000],[0.00000000,0.43526380,-0.90030296,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.860,249.900,0.000],[0.00000000,0.43526380,-0.90030296,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.664,245.905,-2.500],[0.00000000,0.45342651,-0.89129367,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.468,241.910,-5.000],[0.00000000,0.47084782,-0.88221445,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.207,236.591,-5.000],[0.00000000,0.49303661,-0.87000856,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.942,233.100,-5.000],[0.00000000,0.50571086,-0.86270303,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.676,229.610,-5.000],[0.00000000,0.51801728,-0.85537015,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.410,226.119,-5.000],[0.00000000,0.52999074,-0.84800343,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.145,222.628,-5.000],[0.00000000,0.54166193,-0.84059643,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.578,217.206,-5.000],[0.00000000,0.56119065,-0.82768656,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.011,211.784,-5.000],[0.00000000,0.58007705,-0.81456161,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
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
    MoveL [[177.140,187.842,-5.000],[0.00000000,0.54952918,-0.83547452,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[177.307,187.102,-5.000],[0.00000000,0.54957699,-0.83544308,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[181.907,166.902,-5.000],[0.00000000,0.55129651,-0.83430939,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.442,147.495,-5.000],[0.00000000,0.55372561,-0.83269919,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.910,128.879,-5.000],[0.00000000,0.55565633,-0.83141208,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.090,128.142,-5.000],[0.00000000,0.55571435,-0.83137330,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[192.982,120.369,0.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.982,120.369,5.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.982,120.369,6.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.982,120.369,15.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_280()
    MoveL [[181.816,199.717,6.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.816,199.717,5.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[181.816,199.717,0.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.572,191.912,-5.000],[0.00000000,0.54941523,-0.83554946,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.300,188.675,-5.000],[0.00000000,0.54957697,-0.83544309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.892,168.513,-5.000],[0.00000000,0.55129647,-0.83430942,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.417,149.146,-5.000],[0.00000000,0.55372555,-0.83269923,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.875,130.575,-5.000],[0.00000000,0.55565630,-0.83141210,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.660,127.351,-5.000],[0.00000000,0.55585261,-0.83128086,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.552,119.578,0.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.552,119.578,5.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.552,119.578,6.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.552,119.578,15.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_281()
    MoveL [[189.371,198.794,6.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.371,198.794,5.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.371,198.794,0.000],[0.00000000,0.54902521,-0.83580579,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.127,190.989,-5.000],[0.00000000,0.54952915,-0.83547455,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.293,190.248,-5.000],[0.00000000,0.54957695,-0.83544310,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[195.877,170.124,-5.000],[0.00000000,0.55129642,-0.83430945,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.392,150.798,-5.000],[0.00000000,0.55372550,-0.83269927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.840,132.271,-5.000],[0.00000000,0.55565627,-0.83141212,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[205.019,131.533,-5.000],[0.00000000,0.55571429,-0.83137334,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.912,123.760,0.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.912,123.760,5.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.912,123.760,6.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.912,123.760,15.000],[0.00000000,0.55632577,-0.83096428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_282()
    MoveL [[226.435,121.791,6.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.435,121.791,5.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.435,121.791,0.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[225.371,129.720,-5.000],[0.00000000,0.51301213,-0.85838136,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[225.270,130.472,-5.000],[0.00000000,0.51313113,-0.85831022,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.775,155.323,-5.000],[0.00000000,0.51736476,-0.85576498,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.056,179.417,-5.000],[0.00000000,0.52323905,-0.85218595,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.116,202.754,-5.000],[0.00000000,0.52782329,-0.84935421,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[213.984,203.502,-5.000],[0.00000000,0.52795940,-0.84926961,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[212.594,211.380,0.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.594,211.380,5.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.594,211.380,6.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.594,211.380,15.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_283()
    MoveL [[233.880,120.207,6.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[233.880,120.207,5.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[233.880,120.207,0.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[232.816,128.136,-5.000],[0.00000000,0.51272851,-0.85855080,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.375,131.425,-5.000],[0.00000000,0.51313121,-0.85831018,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.866,156.368,-5.000],[0.00000000,0.51736492,-0.85576489,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.133,180.560,-5.000],[0.00000000,0.52323924,-0.85218584,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.175,204.000,-5.000],[0.00000000,0.52782339,-0.84935415,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.598,207.268,-5.000],[0.00000000,0.52828381,-0.84906785,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.208,215.146,0.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[219.208,215.146,5.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.208,215.146,6.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.208,215.146,15.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_284()
    MoveL [[240.644,123.697,6.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[240.644,123.697,5.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[240.644,123.697,0.000],[0.00000000,0.51175718,-0.85913013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[239.581,131.626,-5.000],[0.00000000,0.51301226,-0.85838128,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[239.480,132.378,-5.000],[0.00000000,0.51313128,-0.85831014,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[235.958,157.413,-5.000],[0.00000000,0.51736508,-0.85576479,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.209,181.703,-5.000],[0.00000000,0.52323943,-0.85218572,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.234,205.246,-5.000],[0.00000000,0.52782349,-0.84935408,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[228.102,205.993,-5.000],[0.00000000,0.52795958,-0.84926950,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[226.712,213.871,0.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[226.712,213.871,5.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.712,213.871,6.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.712,213.871,15.000],[0.00000000,0.52939320,-0.84837659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_285()
    MoveL [[249.900,165.847,6.000],[0.00000000,0.76610992,-0.64270957,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,165.847,5.000],[0.00000000,0.76610992,-0.64270957,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,165.847,0.000],[0.00000000,0.76610992,-0.64270957,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.754,165.549,-0.208],[0.00000000,0.76610992,-0.64270957,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.681,165.399,-0.312],[0.00000000,0.75171772,-0.65948500,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.608,165.250,-0.415],[0.00000000,0.73695827,-0.67593825,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.510,165.116,-0.519],[0.00000000,0.72183877,-0.69206126,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.412,164.982,-0.623],[0.00000000,0.70636662,-0.70784616,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[247.529,162.409,-2.616],[0.00000000,0.69720648,-0.71687037,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.315,159.689,-4.808],[0.00000000,0.67845734,-0.73463980,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[245.108,159.461,-5.000],[0.00000000,0.67677651,-0.73618854,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[242.968,157.093,-5.000],[0.00000000,0.65913414,-0.75202539,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.490,154.624,-5.000],[0.00000000,0.63934857,-0.76891704,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.882,152.283,-5.000],[0.00000000,0.61922276,-0.78521537,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.149,150.073,-5.000],[0.00000000,0.59888502,-0.80083503,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.291,147.993,-5.000],[0.00000000,0.57846525,-0.81570703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.312,146.046,-5.000],[0.00000000,0.55809045,-0.82978012,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.215,144.231,-5.000],[0.00000000,0.53788068,-0.84302098,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.001,142.549,-5.000],[0.00000000,0.52283490,-0.85243396,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[222.320,142.212,-5.000],[0.00000000,0.52240425,-0.85269795,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,0.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,5.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,6.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,15.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
ENDMODULE
