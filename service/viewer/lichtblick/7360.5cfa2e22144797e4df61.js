(()=>{(self.webpackChunk=self.webpackChunk||[]).push([[1590,3971,6352,7360,9209],{26352(_,e,s){"use strict";const c={nextTick:(r,...u)=>{queueMicrotask(()=>{r(...u)})},title:"browser",browser:!0,env:{},argv:[]};s.d(e,["A",0,c])},92037(){}}]);})();

//# sourceMappingURL=7360.5cfa2e22144797e4df61.js.map