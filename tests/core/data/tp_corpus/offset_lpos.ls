/PROG  OFFSET_LPOS
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "";
PROG_SIZE	= 612;
CREATE		= DATE 24-03-11  TIME 17:10:42;
MODIFIED	= DATE 24-03-12  TIME 08:14:06;
FILE_NAME	= ;
VERSION		= 0;
LINE_COUNT	= 6;
MEMORY_SIZE	= 1024;
PROTECT		= READ_WRITE;
TCD:  STACK_SIZE	= 0,
      TASK_PRIORITY	= 50,
      TIME_SLICE	= 0,
      BUSY_LAMP_OFF	= 0,
      ABORT_REQUEST	= 0,
      PAUSE_REQUEST	= 0;
DEFAULT_GROUP	= 1,*,*,*,*;
CONTROL_CODE	= 00000000 00000000;
/APPL
/MN
   1:  PR[1]=LPOS    ;
   2:  PR[2]=JPOS    ;
   3:  PR[3,1]=0    ;
   4:  PR[3,2]=0    ;
   5:  PR[3,3]=10    ;
   6:L P[2] 100mm/sec FINE Offset,PR[3]    ;
/POS
P[1:"Perch"]{
   GP1:
	UF : 0, UT : 1,
	J1=     30.000 deg,	J2=     30.000 deg,	J3=     30.000 deg
};
P[2]{
   GP1:
	UF : 0, UT : 1,
	J1=     40.000 deg,	J2=     20.000 deg,	J3=     50.000 deg
};
/END
