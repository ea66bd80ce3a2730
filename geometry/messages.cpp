#include "geometry/messages.h"

#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>

namespace geode {

void route_cad_messages(bool verbose) {
  // TOOLCHAIN.md: STEP transfer prints statistics on stdout through the default printer.
  const Handle(Message_Messenger)& m = Message::DefaultMessenger();
  m->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  if (verbose) m->AddPrinter(new Message_PrinterOStream("cerr", false, Message_Warning));
}

}  // namespace geode
