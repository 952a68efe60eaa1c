// The visibility of the emc framework's API: the library is built with hidden symbols, so what a
// course program calls is marked default. Installed as <emc/api.h>; C++11.
#ifndef EMC_API_H_
#define EMC_API_H_

#ifndef EMC_FRAMEWORK_API  // a build may set its own
#if defined(__GNUC__)
#define EMC_FRAMEWORK_API __attribute__((visibility("default")))
#else
#define EMC_FRAMEWORK_API
#endif
#endif

#endif  // EMC_API_H_
