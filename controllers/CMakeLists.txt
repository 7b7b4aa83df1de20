# controllers
