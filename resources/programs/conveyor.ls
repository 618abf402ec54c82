/PROG  CONVEYOR
/ATTR
COMMENT = "Pick three parts off the running belt at its photo-eye into the bin";
/MN
   1:  !deltasim --scene conveyor: belt on DO[1], photo-eye on DI[1] ;
   2:  !RO[1]: ON = suction. RI[1]: ON = a part under the cup ;
   3:  !The belt runs only while the robot waits at the station ;
   4:  !PR[2]: offset of this part's place in the bin ;
   5:  R[1:parts]=0 ;
   6:  RO[1]=OFF ;
   7:  PR[2,1]=0 ;
   8:  PR[2,2]=0 ;
   9:  PR[2,3]=0 ;
  10:  J P[1:Over the station] 50% FINE ;
  11:  LBL[1:Next part] ;
  12:  DO[1:belt]=ON ;
  13:  WAIT DI[1:photo-eye]=ON TIMEOUT,LBL[99] ;
  14:  DO[1:belt]=OFF ;
  15:  L P[2:Pick] 100mm/sec FINE ;
  16:  WAIT RI[1]=ON TIMEOUT,LBL[98] ;
  17:  RO[1]=ON ;
  18:  WAIT 0.3(sec) ;
  19:  L P[1:Over the station] 200mm/sec CNT50 ;
  20:  PR[2,1]=R[1:parts]*20-20 ;
  21:  L P[3:Above place] 200mm/sec CNT50 Offset,PR[2] ;
  22:  L P[4:Place] 50mm/sec FINE Offset,PR[2] ;
  23:  RO[1]=OFF ;
  24:  WAIT 0.3(sec) ;
  25:  L P[3:Above place] 200mm/sec CNT50 Offset,PR[2] ;
  26:  R[1:parts]=R[1:parts]+1 ;
  27:  L P[1:Over the station] 200mm/sec FINE ;
  28:  IF R[1:parts]<3,JMP LBL[1] ;
  29:  END ;
  30:  LBL[98:Missed it] ;
  31:  MESSAGE[The part stopped away from the pick] ;
  32:  END ;
  33:  LBL[99:No part] ;
  34:  DO[1:belt]=OFF ;
  35:  MESSAGE[No part came to the photo-eye] ;
/POS
P[1:"Over the station"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 61.590 deg,	J2 = 35.698 deg,	J3 = 53.576 deg
};
P[2:"Pick"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 70.332 deg,	J2 = 45.647 deg,	J3 = 62.604 deg
};
P[3:"Above place"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 38.469 deg,	J2 = 69.439 deg,	J3 = 40.985 deg
};
P[4:"Place"]{
   GP1:
	UF : 0, UT : 0,
	J1 = 43.387 deg,	J2 = 73.504 deg,	J3 = 45.813 deg
};
/END
