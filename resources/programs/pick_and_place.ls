/PROG  PICK_AND_PLACE
/ATTR
COMMENT = "Pick up to three parts with the effector RO[1] while the sensor RI[1] sees them";
/MN
   1:  !Effector RO[1]: ON = grip. Sensor RI[1]: ON = part present ;
   2:  R[1:parts]=0 ;
   3:  RO[1]=OFF ;
   4:  J P[1:Home] 50% FINE ;
   5:  LBL[1:Next part] ;
   6:  WAIT RI[1]=ON TIMEOUT,LBL[99] ;
   7:  L P[2:Above pick] 200mm/sec CNT50 ;
   8:  L P[3:Pick] 50mm/sec FINE ;
   9:  RO[1]=ON ;
  10:  WAIT 0.3(sec) ;
  11:  L P[2:Above pick] 200mm/sec CNT50 ;
  12:  L P[4:Above place] 200mm/sec CNT50 ;
  13:  L P[5:Place] 50mm/sec FINE ;
  14:  RO[1]=OFF ;
  15:  WAIT 0.3(sec) ;
  16:  L P[4:Above place] 200mm/sec CNT50 ;
  17:  R[1:parts]=R[1:parts]+1 ;
  18:  IF R[1:parts]<3,JMP LBL[1] ;
  19:  J P[1:Home] 50% FINE ;
  20:  END ;
  21:  LBL[99:No part] ;
  22:  MESSAGE[No part seen within the wait timeout] ;
  23:  J P[1:Home] 50% FINE ;
/POS
P[1:"Home"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 29.824 deg,	J2 = 29.824 deg,	J3 = 29.824 deg
};
P[2:"Above pick"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 56.588 deg,	J2 = 35.851 deg,	J3 = 74.360 deg
};
P[3:"Pick"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 68.785 deg,	J2 = 48.702 deg,	J3 = 86.783 deg
};
P[4:"Above place"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 64.287 deg,	J2 = 71.676 deg,	J3 = 32.045 deg
};
P[5:"Place"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 76.553 deg,	J2 = 84.106 deg,	J3 = 45.121 deg
};
/END
