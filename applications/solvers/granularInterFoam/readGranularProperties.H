Info<< "Reading granularProperties\n" << endl;
granularProperties granularProps(mesh);
