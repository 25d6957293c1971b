#include "command/storeaccess.h"

#include "document/homelocation.h"
#include "store/location.h"
#include "store/store.h"

namespace musb::command {

void addDatabaseOptions(Context &ctx, bool withHome)
{
    ctx.addValueOption(QStringLiteral("db"), QStringLiteral("DB"),
                       QStringLiteral("the database: a file or postgresql://user[:password]@host:port/dbname "
                                      "(default: %1)")
                           .arg(store::Location::defaultSqlite().path));
    if (withHome)
        ctx.addValueOption(QStringLiteral("home"), QStringLiteral("NAME"), QStringLiteral("the home's name in the database"));
}

std::unique_ptr<store::Store> openStore(const Context &ctx, Access access)
{
    store::OpenOptions options;
    options.create = access == Access::Create;
    options.readOnly = access == Access::Read;
    if (!ctx.isSet(QStringLiteral("db")))
        return storeCall([&] { return store::Store::openDefault(doc::defaultHomeFile(), options); });
    const QString db = ctx.value(QStringLiteral("db"));
    try {
        return std::make_unique<store::Store>(db, options);
    } catch (const store::StoreError &error) {
        QString message = error.message();
        if (error.kind() == store::StoreError::Kind::Unavailable && message.startsWith(u"there is no database"))
            message += QStringLiteral(" (musb db init --db %1 creates one)").arg(store::Location::parse(db).display());
        throw CommandExit::input(message);
    }
}

QString requireHome(const Context &ctx)
{
    return ctx.required(QStringLiteral("home"));
}

} // namespace musb::command
