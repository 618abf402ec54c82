/PROG  PICK_AND_PLACE
/ATTR
COMMENT = "Pick the table's three parts into the bin with the suction gripper RO[1]";
/MN
   1:  !deltasim --scene table: parts at x 40, y -30 0 30, the bin at x -45 ;
   2:  !RO[1]: ON = suction. RI[1]: ON = a part under the cup ;
   3:  !PR[1]: offset of this part's pick, PR[2]: of its place ;
   4:  R[1:parts]=0 ;
   5:  RO[1]=OFF ;
   6:  PR[1,1]=0 ;
   7:  PR[1,3]=0 ;
   8:  PR[2,1]=0 ;
   9:  PR[2,3]=0 ;
  10:  J P[1:Home] 50% FINE ;
  11:  LBL[1:Next part] ;
  12:  PR[1,2]=R[1:parts]*30-30 ;
  13:  PR[2,2]=R[1:parts]*25-25 ;
  14:  L P[2:Above pick] 200mm/sec CNT50 Offset,PR[1] ;
  15:  L P[3:Pick] 50mm/sec FINE Offset,PR[1] ;
  16:  WAIT RI[1]=ON TIMEOUT,LBL[99] ;
  17:  RO[1]=ON ;
  18:  WAIT 0.3(sec) ;
  19:  L P[2:Above pick] 200mm/sec CNT50 Offset,PR[1] ;
  20:  L P[4:Above place] 200mm/sec CNT50 Offset,PR[2] ;
  21:  L P[5:Place] 50mm/sec FINE Offset,PR[2] ;
  22:  RO[1]=OFF ;
  23:  WAIT 0.3(sec) ;
  24:  L P[4:Above place] 200mm/sec CNT50 Offset,PR[2] ;
  25:  R[1:parts]=R[1:parts]+1 ;
  26:  IF R[1:parts]<3,JMP LBL[1] ;
  27:  J P[1:Home] 50% FINE ;
  28:  END ;
  29:  LBL[99:No part] ;
  30:  MESSAGE[No part under the cup] ;
  31:  J P[1:Home] 50% FINE ;
/POS
P[1:"Home"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 29.824 deg,	J2 = 29.824 deg,	J3 = 29.824 deg
};
P[2:"Above pick"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 50.781 deg,	J2 = 36.931 deg,	J3 = 63.190 deg
};
P[3:"Pick"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 59.932 deg,	J2 = 46.808 deg,	J3 = 71.889 deg
};
P[4:"Above place"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 49.558 deg,	J2 = 63.573 deg,	J3 = 33.645 deg
};
P[5:"Place"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 54.059 deg,	J2 = 67.697 deg,	J3 = 38.715 deg
};
/END
