"use strict";(()=>{(self.webpackChunk=self.webpackChunk||[]).push([[5456],{95456(E,n,e){e.r(n);var s=e(53085);const u=s.ImagePanel;e.d(n,["default",0,u])}}]);})();

//# sourceMappingURL=5456.6911b2cb3fd5c3a7446f.js.map