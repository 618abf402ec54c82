/PROG  IF_ASSIGNMENT
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "";
PROG_SIZE	= 612;
CREATE		= DATE 24-03-11  TIME 17:10:42;
MODIFIED	= DATE 24-03-12  TIME 08:14:06;
FILE_NAME	= ;
VERSION		= 0;
LINE_COUNT	= 4;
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
   1:  F[1:scan]=(OFF) ;
   2:  IF (DI[1:sensor] AND !F[2:once]),F[1:scan]=(ON) ;
   3:  IF (F[1:scan]),R[100:count]=(R[100:count]+1) ;
   4:  IF (R[1]<50),R[1]=(50) ;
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
